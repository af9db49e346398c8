// Uses the installed package: the header-only wrench model and the compiled library's version.
#include <cmath>
#include <cstdio>
#include <cstring>

#include <wrench_balancing/wrench_balancing.hpp>

int main() {
  using wrench_balancing::Vector3;
  const auto result = wrench_balancing::model::evaluate(Vector3(-0.1, 0, 0), Vector3(0.1, 0, 0),
                                                        Vector3(0.05, 0, 0), Vector3(0, 0, -10));
  if (result.status != wrench_balancing::Status::kOk) return 1;
  // COM a quarter of the way from p2: arm 1 carries 2.5 N, arm 2 carries 7.5 N.
  const bool ok = std::abs(result.quantities.f1.z() + 2.5) < 1e-12 &&
                  std::abs(result.quantities.f2.z() + 7.5) < 1e-12 &&
                  std::strcmp(wrench_balancing::version(), "0.1.0") == 0;
  std::printf("consumer: f1 = %.3f N, f2 = %.3f N, library %s: %s\n", result.quantities.f1.z(),
              result.quantities.f2.z(), wrench_balancing::version(), ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
