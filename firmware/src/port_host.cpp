// Board layer of the native host build of the firmware application: the same
// loop and output, on stdout, with no instruction counter and no stack probe.
#include <cstdio>
#include <cstdlib>

#include "port.hpp"

namespace fw {

void write(const char* s, std::size_t n) noexcept { std::fwrite(s, 1, n, stdout); }

void exit(int code) noexcept {
  std::fflush(stdout);
  std::exit(code);
}

void board_init() noexcept {}
const char* platform_name() noexcept { return "host (native float build)"; }
bool has_counter() noexcept { return false; }

}  // namespace fw
