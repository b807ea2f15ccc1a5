#pragma once
// The error every MapStore operation throws for a bad store (missing, not
// ours, other version, truncated, corrupt rows) or a failed write. The message
// names the store file and the problem.
#include <stdexcept>

namespace vtr::map {

class MapStoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtr::map
