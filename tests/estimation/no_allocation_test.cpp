// Proves that the real-time paths (filter update in both covariance forms, change detector,
// ComEstimator, preprocessing) never touch the heap: this test executable replaces the global
// allocation functions with counting ones.
// These replacements pair malloc with free on purpose; once inlined (-O1 and up) GCC cannot
// see that operator new and operator delete here are the same pair and warns.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <wrench_balancing/estimation/com_estimator.hpp>
#include <wrench_balancing/estimation/ft_preprocessing.hpp>
#include <wrench_balancing/model/wrench_model.hpp>

namespace {
std::atomic<long> g_allocations{0};

void* counted_allocate(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* counted_allocate_aligned(std::size_t size, std::align_val_t alignment) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded == 0 ? a : rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_allocate(size); }
void* operator new[](std::size_t size) { return counted_allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t a) {
  return counted_allocate_aligned(size, a);
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return counted_allocate_aligned(size, a);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace wrench_balancing::estimation {
namespace {

ComMeasurement measurement(double noise) {
  const Vector3 p1(-0.14, 0, 0), p2(0.14, 0, 0);
  const model::WrenchModelQuantities q =
      model::evaluate(p1, p2, Vector3(0.02, 0.01, 0), Vector3(0, 0, -3.5)).quantities;
  return ComMeasurement{q.f1, q.tau1 + Vector3(noise, -noise, 0), q.f2, q.tau2, p1, p2};
}

TEST(NoAllocation, CountingAllocatorSeesAllocations) {
  const long before = g_allocations.load();
  auto* p =
      new std::vector<int>(100);  // the counter must see this, or the tests below prove nothing
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);
}

TEST(NoAllocation, FilterUpdateInBothFormsDoesNotAllocate) {
  for (CovarianceUpdate form : {CovarianceUpdate::kInformation, CovarianceUpdate::kJoseph}) {
    ComKalmanFilterOptions options;
    options.covariance_update = form;
    ComKalmanFilter filter(options);  // construction may allocate; the updates may not
    ComMeasurement bad = measurement(0.0);
    bad.f1.x() = std::nan("");
    ComMeasurement outlier = measurement(50.0);
    const long before = g_allocations.load();
    double sink = 0.0;
    for (int k = 0; k < 1000; ++k) {
      sink += filter.update(measurement(1e-3 * (k % 7)), 1e-3).nis;
      sink += filter.update(bad, 1e-3).nis;
      sink += filter.update(outlier, 1e-3).nis;
      sink += filter.update(measurement(0.0), -1.0).nis;
    }
    EXPECT_EQ(g_allocations.load() - before, 0);
    EXPECT_TRUE(std::isfinite(sink));
    EXPECT_EQ(filter.count(ComUpdateStatus::kInnovationGate), 1000u);
  }
}

TEST(NoAllocation, EstimatorWithChangeDetectionDoesNotAllocate) {
  ComEstimator estimator;
  const long before = g_allocations.load();
  for (int k = 0; k < 3000; ++k) {
    ComMeasurement m = measurement(1e-3 * (k % 5));
    if (k >= 1500) m.f1.z() -= 1.0;  // a load change: alarm, covariance restart, detector reset
    estimator.update(m, k * 0.01);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GE(estimator.changes(), 1u);
}

TEST(NoAllocation, PreprocessingDoesNotAllocate) {
  RawWrenchSample s;
  s.X_BT.translation() = Vector3(0.3, 0, 0.2);
  s.p_TG = Vector3(0.1, 0, 0);
  s.F_So_S_raw = Wrench(Vector3(0, 0, -5), Vector3(0.1, 0, 0));
  ToolParameters tool;
  tool.mass = 0.5;
  const long before = g_allocations.load();
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    s.F_So_S_raw.force().x() = 1e-3 * k;
    sink += preprocess_wrench(s, tool).F_G_T.torque().y();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace wrench_balancing::estimation
