# Placeholder until the validate subcommand lands: `cdecom validate` reports that it is missing.
target_sources(cdecom PRIVATE cdecom/validate_missing.cpp)
