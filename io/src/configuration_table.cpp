#include "cdecom/io/configuration_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cdecom/error.h"

namespace cdecom {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string column_name(std::size_t c) {
  static const char* names[] = {"kappa", "s", "phi"};
  return names[c % 3] + std::to_string(c / 3 + 1);
}

}  // namespace

std::string configuration_header(std::size_t sections) {
  std::string h;
  for (std::size_t c = 0; c < 3 * sections; ++c) h += (c ? "," : "") + column_name(c);
  return h;
}

std::vector<ConfigurationRow> parse_configuration_table(const std::string& text, const std::string& source,
                                                        const ArmDescription& arm, CapModel caps) {
  const std::size_t n = arm.sections.size();
  const std::string expected = configuration_header(n);
  std::stringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  std::vector<ConfigurationRow> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split(trim(line));
    if (!have_header) {
      std::string got;
      for (std::size_t c = 0; c < cells.size(); ++c) got += (c ? "," : "") + cells[c];
      if (got != expected) {
        std::string hint;
        if (cells.size() % 3 == 0 && cells.size() != 3 * n && got == configuration_header(cells.size() / 3))
          hint = " (the table has " + std::to_string(cells.size() / 3) + " sections but the arm has " +
                 std::to_string(n) + ")";
        throw InputError(source + ": line " + std::to_string(line_no) + ": header must be '" + expected +
                         "' for an arm of " + std::to_string(n) + " sections, got '" + got + "'" + hint);
      }
      have_header = true;
      continue;
    }
    const std::string at = source + ": line " + std::to_string(line_no) + " (config " +
                           std::to_string(rows.size() + 1) + ")";
    if (cells.size() != 3 * n)
      throw InputError(at + ": expected " + std::to_string(3 * n) + " values, got " + std::to_string(cells.size()));
    ConfigurationRow row;
    row.line = line_no;
    row.sections.resize(n);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const char* begin = cells[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(begin, &end);
      if (cells[c].empty() || end == begin || *end != '\0')
        throw InputError(at + ", column " + column_name(c) + ": not a number ('" + cells[c] + "')");
      if (!std::isfinite(v) || errno == ERANGE)
        throw InputError(at + ", column " + column_name(c) + ": must be finite (got '" + cells[c] + "')");
      Section& sec = row.sections[c / 3];
      (c % 3 == 0 ? sec.kappa : c % 3 == 1 ? sec.s : sec.phi) = v;
    }
    Arm candidate;
    for (std::size_t i = 0; i < n; ++i) {
      row.sections[i].w = arm.sections[i].radius;
      candidate.sections.push_back(row.sections[i]);
    }
    try {
      validate_arm(candidate, caps);
    } catch (const InputError& e) {
      throw InputError(at + ": " + e.what());
    }
    rows.push_back(std::move(row));
  }
  if (!have_header) throw InputError(source + ": file is empty (expected header '" + expected + "')");
  if (rows.empty()) throw InputError(source + ": no configurations after the header");
  return rows;
}

std::vector<ConfigurationRow> load_configuration_table(const std::string& path, const ArmDescription& arm,
                                                       CapModel caps) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be opened for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_configuration_table(ss.str(), path, arm, caps);
}

}  // namespace cdecom
