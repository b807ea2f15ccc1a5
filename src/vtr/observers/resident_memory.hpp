#pragma once
// Resident memory of this process, as the kernel reports it in /proc/self/status (VmRSS:
// pages in RAM now; VmHWM: the peak). Linux only; nothing elsewhere.
#include <optional>
#include <string>

namespace vtr::observers {

/// The value of a "Key:  1234 kB" line of a /proc status text in megabytes (1e6 bytes), or
/// nothing when the text has no such line.
std::optional<double> statusFieldMb(const std::string& status_text, const std::string& key);

/// VmRSS of this process in MB, or nothing when /proc/self/status cannot be read.
std::optional<double> residentMb();

}  // namespace vtr::observers
