// Reading a case from YAML and writing it back with every default filled in.

#ifndef HYDROFIT_CASE_IO_H_
#define HYDROFIT_CASE_IO_H_

#include <string>
#include <vector>

#include "hydrofit/case_config.h"
#include "hydrofit/overrides.h"

namespace hydrofit {

/// Reads and checks a case file. A case may name `base: OTHER.yaml` (path
/// relative to the case file): the base is read first and the case's keys
/// override it, maps merged key by key, lists and scalars replaced whole.
/// Throws InputError naming the file, line, key path, value and expectation
/// for: unreadable file, YAML syntax, unknown key, missing required key, wrong
/// type, out-of-range value, unknown enumerator.
CaseConfig ReadCase(const std::string& path);

/// ReadCase with the command line's `--set` overrides applied on top of the
/// file and its bases, in order, before the case is checked; a mistake in
/// an override's value is reported as "--set KEY=VALUE: KEY: ..."
/// (overrides.h).
CaseConfig ReadCase(const std::string& path,
                    const std::vector<KeyOverride>& overrides);

/// Parses a case from YAML text; `source_name` is used in messages and as the
/// directory for relative paths (its parent directory).
CaseConfig ParseCase(const std::string& yaml_text,
                     const std::string& source_name);
/// ParseCase with `--set` overrides, as ReadCase applies them.
CaseConfig ParseCase(const std::string& yaml_text,
                     const std::string& source_name,
                     const std::vector<KeyOverride>& overrides);

/// The case as YAML with every default filled in (angles back in degrees,
/// keys as in the input). ParseCase(WriteCaseYaml(c)) reproduces c.
std::string WriteCaseYaml(const CaseConfig& config);

}  // namespace hydrofit

#endif  // HYDROFIT_CASE_IO_H_
