// Errors are values: the wasm build has no C++ exceptions, and a failed build must leave the module usable.
#pragma once
#include <string>
#include <utility>

namespace rlod {

struct Status {
  bool ok = true;
  std::string message;
  bool cancelled = false;  // the caller's progress callback asked to stop

  static Status success() { return {}; }
  static Status error(std::string text) { return {false, std::move(text)}; }
  static Status cancel() { return {false, "the build was cancelled", true}; }
};

}  // namespace rlod
