#pragma once
// A job's identity (SPEC §3): a short hash of the canonical form of its fully resolved scene,
// so that the same parameters give the same id and directory whatever their order or
// spelling in the files.
//
// Canonical form: JSON-like text of the YAML tree with mapping keys sorted, lists in order,
// numbers in one spelling (integers as integers, other floats in the shortest form that
// reads back to the same double: 0.1, 1e-1 and 0.10 are all `0.1`; 1, 1.0 and 1e0 are all
// `1`), booleans and null in one spelling, strings quoted. A quoted scalar is always a
// string, as the scene reader takes it.
#include <string>

#include <yaml-cpp/yaml.h>

namespace isph::campaign {

// The canonical text of a YAML node (see above).
std::string canonical_form(const YAML::Node& n);

// The canonical text of one value as shown to people (parameters in `campaign expand` and
// `status`, matrix columns of summary.csv): a scalar without quotes, anything else as its
// canonical form.
std::string value_text(const YAML::Node& n);

// 12 hex digits (48 bits) of XXH64 over canonical_form of the YAML text.
std::string job_id(const std::string& resolved_scene_yaml);

// The canonical number text of a scalar, or "" when it is not a number.
std::string canonical_number(const std::string& scalar);

}  // namespace isph::campaign
