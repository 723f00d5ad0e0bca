#pragma once
// [material.size] of a scenario, and of a design case at prototype scale: one reader for both
// (keys in docs/scenarios.md). Private to the data library.
#include <string>

#include <rampart/engine/generation.h>

#include "table_reader.h"

namespace rampart::data {

// `where` receives the table's file:line for later messages about the distribution.
engine::SizeDistribution read_size(TableReader t, std::string& where);

}  // namespace rampart::data
