// SmallFunction: small captures stay inline, large ones go to the heap, every callable is
// destroyed exactly once across moves, and the kernel runs both kinds.
#include "skinsim/scheduler/small_function.h"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <vector>

#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {
namespace {

struct Counted {
  static inline int alive = 0;
  int* calls;
  explicit Counted(int* c) : calls(c) { ++alive; }
  Counted(Counted&& o) noexcept : calls(o.calls) { ++alive; }
  Counted(const Counted& o) : calls(o.calls) { ++alive; }
  ~Counted() { --alive; }
  void operator()() const { ++*calls; }
};

TEST(SmallFunction, InlineAndHeapStorage) {
  int calls = 0;
  SmallFunction<void()> small([p = &calls, q = 1, r = 2.0] { *p += q + static_cast<int>(r); });
  EXPECT_TRUE(small.is_inline());
  std::array<double, 32> big{};
  big[31] = 5;
  SmallFunction<void()> large([big, p = &calls] { *p += static_cast<int>(big[31]); });
  EXPECT_FALSE(large.is_inline());
  small();
  large();
  EXPECT_EQ(calls, 8);
  EXPECT_TRUE(SmallFunction<void()>::fits_inline<Counted>());
}

TEST(SmallFunction, MovesDestroyExactlyOnce) {
  int calls = 0;
  {
    std::vector<SmallFunction<void()>> v;
    for (int i = 0; i < 100; ++i) v.emplace_back(Counted(&calls));  // reallocations move
    EXPECT_EQ(Counted::alive, 100);
    SmallFunction<void()> moved = std::move(v[3]);
    EXPECT_FALSE(static_cast<bool>(v[3]));
    moved();
    v[4] = std::move(moved);
    EXPECT_EQ(Counted::alive, 99);  // v[4]'s old callable was destroyed
    v[4]();
    v[5].reset();
    EXPECT_EQ(Counted::alive, 98);
  }
  EXPECT_EQ(Counted::alive, 0);
  EXPECT_EQ(calls, 2);
}

TEST(SmallFunction, KernelRunsLargeCapturesAndReleasesThem) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  auto token = std::make_shared<int>(7);
  std::array<std::int64_t, 20> payload{};
  payload[19] = 11;
  std::int64_t sum = 0;
  k.schedule(SimTime::ns(1), 0, a, "big", [payload, token, &sum] { sum += payload[19] + *token; });
  EXPECT_EQ(token.use_count(), 2);
  k.run();
  EXPECT_EQ(sum, 18);
  EXPECT_EQ(token.use_count(), 1);  // the dispatched callback was destroyed
}

}  // namespace
}  // namespace skinsim::scheduler
