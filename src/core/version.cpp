#include <wrench_balancing/core/version.hpp>

namespace wrench_balancing {

const char* version() noexcept { return WRENCH_BALANCING_VERSION_STRING; }

}  // namespace wrench_balancing
