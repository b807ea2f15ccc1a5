// vtr map copy / vtr map checkpoint: the safe ways to copy a route's map and to make it one
// file again (docs/map-format.md "Copying a map"). A store in WAL mode (a teach killed, or
// one whose final checkpoint hit a full disk) is whole only with FILE-wal beside it: a copy
// of FILE alone does not open.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "file_roles.hpp"
#include "vtr/map/map_store.hpp"

namespace vtr::cli {

void addMapFileCommands(CLI::App& map) {
  struct CopyOptions {
    std::string from, to;
    bool replace = false;
  };
  auto copy_opt = std::make_shared<CopyOptions>();
  auto* copy = map.add_subcommand(
      "copy", "Copy a map store to a new single file, with what is still in its WAL");
  copy->add_option("route", copy_opt->from, "Map store file to copy")->required();
  copy->add_option("destination", copy_opt->to, "New map store file")->required();
  copy->add_flag("--replace", copy_opt->replace, "Overwrite an existing map store there");
  copy->callback([copy_opt] {
    FileRoles().map("route", copy_opt->from).output("destination", copy_opt->to).check();
    map::MapStore::copy(copy_opt->from, copy_opt->to, copy_opt->replace);
    const map::MapStore copied = map::MapStore::open(copy_opt->to);
    std::printf("copied %s to %s: %zu submaps, %.2f MB, one file\n", copy_opt->from.c_str(),
                copy_opt->to.c_str(), copied.submapCount(),
                static_cast<double>(copied.fileBytes()) / 1e6);
  });
  auto route = std::make_shared<std::string>();
  auto* checkpoint = map.add_subcommand(
      "checkpoint", "Fold a map store's WAL into it, leaving one file (after a full disk)");
  checkpoint->add_option("route", *route, "Map store file")->required();
  checkpoint->callback([route] {
    const std::int64_t folded = map::MapStore::checkpoint(*route);
    const map::MapStore store = map::MapStore::open(*route);
    std::printf("%s: one file, %.2f MB (%.2f MB of WAL folded in)\n", route->c_str(),
                static_cast<double>(store.fileBytes()) / 1e6, static_cast<double>(folded) / 1e6);
  });
}

}  // namespace vtr::cli
