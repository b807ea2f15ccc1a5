#pragma once
// What every fuzz target shares: a scratch folder of its own process for readers that take a
// path, and the one rule of these targets: a reader either returns or throws its documented
// error type with a message naming the input; anything else (another exception type, an
// error that does not say which file, a crash, a sanitizer report) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <typeinfo>

namespace vtr::fuzz {

/// $TMPDIR/vtr-fuzz-<pid>: made on first use, removed at a normal exit.
const std::filesystem::path& scratchDir();

/// Writes `size` bytes to scratchDir()/name (made again each call; folders created) and
/// returns its path.
std::filesystem::path writeScratchFile(const std::string& name, const std::uint8_t* data,
                                       std::size_t size);
/// The same for text.
std::filesystem::path writeScratchFile(const std::string& name, std::string_view text);

/// Reports a finding and aborts, which libFuzzer records as a crash with its input.
[[noreturn]] void finding(const std::string& what);

/// Runs `read`. True when it returned; false when it threw an `Error` whose what() contains
/// `must_name` (a correct refusal of bad input). Any other exception is a finding.
template <class Error, class Read>
bool readsOrRefuses(Read&& read, const std::string& must_name) {
  try {
    read();
    return true;
  } catch (const Error& e) {
    const std::string message = e.what();
    if (message.find(must_name) == std::string::npos)
      finding("the error does not name '" + must_name + "': " + message);
    return false;
  } catch (const std::exception& e) {
    finding(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    finding("unexpected exception that is not a std::exception");
  }
}

/// Runs `step`, which must not throw (a round trip of what a reader accepted): any exception
/// is a finding.
template <class Step>
void mustSucceed(Step&& step, const std::string& what) {
  try {
    step();
  } catch (const std::exception& e) {
    finding(what + " failed: " + typeid(e).name() + ": " + e.what());
  } catch (...) {
    finding(what + " failed with an exception that is not a std::exception");
  }
}

}  // namespace vtr::fuzz
