#pragma once
// Small valid map data for the map fuzz targets and their seeds: three submaps of a short
// straight route (a few landmarks each, edges between neighbours), the metadata of their
// store and an experience of a repeat pass.
#include <filesystem>
#include <vector>

#include "vtr/map/experience.hpp"
#include "vtr/map/map_metadata.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/submap.hpp"

namespace vtr::fuzz {

std::vector<map::Submap> fixtureSubmaps();
map::MapMetadata fixtureMetadata();
map::SubmapExperience fixtureExperience(map::SubmapId submap, map::PassId pass);

/// Creates `file` (replacing it): a complete store of format version 2 with the fixture
/// submaps and one finished repeat pass with an experience of submap 1, or of version 1 (no
/// passes or experiences), in pages of `page_size` bytes (small ones make small seeds).
void makeFixtureStore(const std::filesystem::path& file, int version, int page_size);

/// Reads all there is in `store` the way the CLI and the pipelines do: the listings, every
/// submap and every experience.
void readEverything(const map::MapStore& store);

}  // namespace vtr::fuzz
