#pragma once
// cdecom validate --self-collision: the exact self query, and the self versions of the methods
// given, against the self-collision oracle (groundtruth/self_oracle.h) on a configuration set.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/groundtruth/configuration_sets.h"
#include "options.h"

namespace cdecom::cli {

// The four files of one validation run, each atomically: STEM.csv (per configuration),
// STEM-summary.{csv,md,meta.json}; the Markdown summary is also printed. Shared by both validations.
void write_validation_run(const std::string& out_dir, const std::string& stem_name, const std::string& rows,
                          const std::string& summary_csv, const std::string& summary_md, const nlohmann::json& meta);

// "a,b,c" as method names (InputError on an empty or repeated name); shared by both validations.
std::vector<std::string> method_list(const std::string& names);

// provenance: git revision, date, machine (filled by validate.cpp), copied into the .meta.json.
int validate_self(const Options& opts, CapModel caps, const ConfigurationSetSpec& spec, std::uint64_t seed,
                  int threads, double tolerance_rel, nlohmann::json provenance);

}  // namespace cdecom::cli
