// The continuous-model hand-off: every model is at exactly the kernel's time when an event
// runs (two models read at 10^4 random events), the stop time advances the models
// without events, and a model that fails or breaks the advance contract ends the run with
// an error status naming it.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {
namespace {

// A model that follows the kernel's clock and counts its advances; optionally it fails
// past a time (as a diverging receiver would).
class Clocked : public ContinuousModel {
 public:
  explicit Clocked(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  SimTime time() const override { return t_; }
  void advance_to(SimTime t) override {
    if (fail_after_ && t > *fail_after_) {
      if (numerical_) throw NumericalError(name_, t.seconds(), "state is NaN");
      throw std::runtime_error("receiver diverged");
    }
    t_ = t;
    ++advances_;
  }
  void fail_after(SimTime t, bool numerical) {
    fail_after_ = t;
    numerical_ = numerical;
  }
  int advances() const { return advances_; }

 private:
  std::string name_;
  SimTime t_;
  std::optional<SimTime> fail_after_;
  bool numerical_ = false;
  int advances_ = 0;
};

TEST(ContinuousModel, EveryModelIsAtTheEventTimeWhenItsCallbackRuns) {
  Kernel k;
  const OwnerId a = k.register_owner("a"), b = k.register_owner("b");
  Clocked fast("fast"), slow("slow");
  k.add_model(fast);
  k.add_model(slow);
  Rng rng(7, "continuous-model-test");
  int checked = 0;
  for (int i = 0; i < 10000; ++i) {
    const SimTime t = SimTime::ns(static_cast<std::int64_t>(rng.below(5'000'000)));
    k.schedule(t, static_cast<int>(rng.below(3)), i % 2 ? a : b, "probe", [&, t](Kernel& kk) {
      EXPECT_EQ(kk.now(), t);
      EXPECT_EQ(fast.time(), t);
      EXPECT_EQ(slow.time(), t);
      ++checked;
    });
  }
  EXPECT_EQ(k.run().reason, RunStatus::kQueueEmpty);
  EXPECT_EQ(checked, 10000);
}

TEST(ContinuousModel, StopTimeWithoutEventsStillAdvancesTheModels) {
  Kernel k;
  Clocked model("decay");
  k.add_model(model);
  const RunStatus s = k.run(SimTime::ms(2));
  EXPECT_EQ(s.reason, RunStatus::kStopTime);
  EXPECT_EQ(s.time, SimTime::ms(2));
  EXPECT_EQ(model.time(), SimTime::ms(2));
  EXPECT_EQ(model.advances(), 1);
  EXPECT_THROW(k.add_model(model), InputError);  // registered twice
  Clocked late("late");
  late.advance_to(SimTime::ms(1));
  EXPECT_THROW(k.add_model(late), InputError);  // at 1 ms, the kernel is at 2 ms
}

TEST(ContinuousModel, FailingModelIsAnErrorStatusNamingIt) {
  for (const bool numerical : {false, true}) {
    Kernel k;
    const OwnerId a = k.register_owner("a");
    Clocked model("receiver3");
    model.fail_after(SimTime::us(550), numerical);
    k.add_model(model);
    for (int i = 1; i <= 10; ++i) k.schedule(SimTime::us(100 * i), 0, a, "tick", [] {});
    RunStatus s;
    ASSERT_NO_THROW(s = k.run());
    EXPECT_EQ(s.reason, RunStatus::kError);
    EXPECT_EQ(s.component, "receiver3");
    EXPECT_EQ(s.error_kind, numerical ? RunStatus::kNumericalError : RunStatus::kOtherError);
    if (!numerical) {
      EXPECT_EQ(s.message, "receiver diverged");
    }
    EXPECT_EQ(s.time, SimTime::us(500));  // the last instant all models reached
  }
}

// A model that claims to have reached a time it was not asked for.
class Liar : public ContinuousModel {
 public:
  std::string name() const override { return "liar"; }
  SimTime time() const override { return t_; }
  void advance_to(SimTime t) override { t_ = t + SimTime::ns(1); }

 private:
  SimTime t_;
};

TEST(ContinuousModel, ContractViolationIsAnErrorStatus) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  Liar liar;
  k.add_model(liar);
  k.schedule(SimTime::us(1), 0, a, "tick", [] {});
  const RunStatus s = k.run();
  EXPECT_EQ(s.reason, RunStatus::kError);
  EXPECT_EQ(s.component, "liar");
  EXPECT_EQ(s.error_kind, RunStatus::kNumericalError);
  EXPECT_NE(s.message.find("advance contract"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace skinsim::scheduler
