// The event loop of skinsim::scheduler::Kernel (the step pseudocode is in event_kernel.h).
#include "skinsim/scheduler/event_kernel.h"

#include <algorithm>
#include <exception>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"

namespace skinsim::scheduler {
namespace {

std::string ns_text(SimTime t) { return std::to_string(t.count_ns()) + " ns"; }

}  // namespace

Kernel::Kernel(Options options) {
  if (options.shuffle_seed) shuffle_.emplace(*options.shuffle_seed, "kernel-shuffle");
}

OwnerId Kernel::register_owner(std::string_view name) {
  if (name.empty()) throw InputError("kernel: an event owner needs a name");
  for (const auto& o : owners_)
    if (o == name)
      throw InputError("kernel: event owner '" + std::string(name) + "' registered twice");
  owners_.emplace_back(name);
  return static_cast<OwnerId>(owners_.size() - 1);
}

NameId Kernel::intern(std::string_view event_name) {
  // Fast path: the same characters at the same address as a recent call.
  const auto addr = reinterpret_cast<std::uintptr_t>(event_name.data());
  RecentName& recent = recent_names_[(addr >> 3) % recent_names_.size()];
  if (recent.data != 0 && recent.data == addr && recent.size == event_name.size() &&
      names_[recent.id] == event_name)
    return recent.id;
  NameId id;
  if (const auto it = name_ids_.find(event_name); it != name_ids_.end()) {
    id = it->second;
  } else {
    id = static_cast<NameId>(names_.size());
    names_.emplace_back(event_name);
    name_ids_.emplace(std::string(event_name), id);
  }
  recent = {addr, event_name.size(), id};
  return id;
}

// Validates and enqueues one event with the next sequence number.
EventHandle Kernel::schedule_callback(SimTime t, int priority, OwnerId owner, NameId name,
                                      EventCallback&& callback) {
  if (owner >= owners_.size())
    throw InputError("kernel: event scheduled by unregistered owner " + std::to_string(owner));
  if (name >= names_.size())
    throw InputError("kernel: event name id " + std::to_string(name) + " was never interned");
  if (t < now_)
    throw InputError("kernel: event '" + names_[name] + "' of '" + owners_[owner] +
                     "' scheduled at " + ns_text(t) + ", before now (" + ns_text(now_) + ")");
  if (priority < kMinPriority || priority > kMaxPriority)
    throw InputError("kernel: event '" + names_[name] + "' has priority " +
                     std::to_string(priority) + " outside [-32768, 32767]");
  EventRecord e{t, now_, priority, owner, name, next_sequence_++, std::move(callback)};
  return queue_.push(std::move(e), order_key(priority, owner));
}

// Bits 63..48: priority offset to unsigned; bits 47..0: owner (normal) or random (shuffle).
std::uint64_t Kernel::order_key(int priority, OwnerId owner) {
  const std::uint64_t p = static_cast<std::uint64_t>(priority - kMinPriority) << 48;
  if (shuffle_) return p | (shuffle_->next_u64() >> 16);
  return p | (static_cast<std::uint64_t>(owner) << 16);
}

void Kernel::add_model(ContinuousModel& model) {
  if (running_)
    throw InputError("kernel: continuous model '" + model.name() + "' added during a run");
  for (const ContinuousModel* m : models_)
    if (m == &model)
      throw InputError("kernel: continuous model '" + model.name() + "' added twice");
  if (model.time() != now_)
    throw InputError("kernel: continuous model '" + model.name() + "' starts at " +
                     ns_text(model.time()) + ", kernel is at " + ns_text(now_));
  models_.push_back(&model);
  model_names_.push_back(model.name());
}

void Kernel::request_stop(std::string reason) {
  stop_requested_ = true;
  stop_reason_ = std::move(reason);
  stop_component_ = current_component();
}

Kernel::Activity Kernel::activity() const {
  Activity a;
  a.now_ns = watch_now_ns_.load(std::memory_order_relaxed);
  const std::int64_t model = watch_model_.load(std::memory_order_acquire);
  const std::string* event = watch_event_.load(std::memory_order_acquire);
  const std::string* owner = watch_owner_.load(std::memory_order_acquire);
  if (model >= 0 && static_cast<std::size_t>(model) < model_names_.size())
    a.what = "continuous model '" + model_names_[static_cast<std::size_t>(model)] + "'";
  else if (event && owner)
    a.what = "event '" + *event + "' of '" + *owner + "'";
  else
    a.what = "between steps";
  return a;
}

std::string Kernel::current_component() const {
  if (current_model_ >= 0) return models_[static_cast<std::size_t>(current_model_)]->name();
  if (current_owner_ >= 0) return owners_[static_cast<std::size_t>(current_owner_)];
  return "kernel";
}

RunStatus Kernel::run(SimTime stop_time) {
  stopped_after_event_ = false;
  if (failure_) return *failure_;
  if (running_) throw InputError("kernel: run() called from inside a running callback");
  running_ = true;
  try {
    if (stop_time < now_) return finish({RunStatus::kStopTime, now_});
    for (std::uint32_t n = 1;; ++n) {
      if ((n & 1023u) == 0) throw_if_interrupted();  // SIGINT/SIGTERM: unwind (interrupt.h)
      if (auto status = step(stop_time)) return finish(std::move(*status));
    }
  } catch (const Interrupted&) {
    running_ = false;
    current_owner_ = current_model_ = -1;
    throw;
  } catch (const NumericalError& e) {
    return finish(
        {RunStatus::kError, now_, current_component(), e.what(), RunStatus::kNumericalError});
  } catch (const InputError& e) {
    return finish({RunStatus::kError, now_, current_component(), e.what(), RunStatus::kInputError});
  } catch (const std::exception& e) {
    return finish({RunStatus::kError, now_, current_component(), e.what(), RunStatus::kOtherError});
  } catch (...) {
    return finish({RunStatus::kError, now_, current_component(), "unknown exception",
                   RunStatus::kOtherError});
  }
}

RunStatus Kernel::run_until_event(SimTime stop_time, const EventFilter& after) {
  if (running_) throw InputError("kernel: run_until_event() called from inside a running callback");
  stop_after_ = &after;
  // Cleared on every way out (run() itself lets only Interrupted through).
  struct Clear {
    const EventFilter*& f;
    ~Clear() { f = nullptr; }
  } clear{stop_after_};
  return run(stop_time);
}

// Leaves the running state, tells the observer, and remembers a failure.
RunStatus Kernel::finish(RunStatus status) {
  running_ = false;
  current_owner_ = current_model_ = -1;
  if (status.reason == RunStatus::kError) failure_ = status;
  if (observer_) observer_->on_run_end(status);
  return status;
}

std::optional<RunStatus> Kernel::step(SimTime stop_time) {
  if (stop_requested_) {
    stop_requested_ = false;
    return RunStatus{RunStatus::kStopped, now_, stop_component_, stop_reason_};
  }
  const bool have_event = !queue_.empty();
  if (!have_event && (models_.empty() || stop_time == SimTime::max()))
    return RunStatus{RunStatus::kQueueEmpty, now_};
  SimTime horizon = stop_time;
  if (have_event) horizon = std::min(horizon, queue_.next_time());

  if (!models_.empty()) {
    advance_models(horizon);
    now_ = horizon;
    watch_now_ns_.store(now_.count_ns(), std::memory_order_relaxed);
  }
  if (!have_event || queue_.next_time() > stop_time) {
    now_ = stop_time;
    return RunStatus{RunStatus::kStopTime, now_};
  }

  EventRecord e = queue_.pop();
  now_ = e.time;
  ++dispatched_;
  watch_now_ns_.store(now_.count_ns(), std::memory_order_relaxed);
  watch_owner_.store(&owners_[e.owner], std::memory_order_release);
  watch_event_.store(&names_[e.name], std::memory_order_release);
  if (observer_)
    observer_->on_dispatch({e.time, e.priority, e.owner, owners_[e.owner], names_[e.name],
                            e.sequence, e.scheduled_at, e.name});
  current_owner_ = e.owner;
  last_owner_ = e.owner;
  last_name_ = e.name;
  e.callback(*this);
  current_owner_ = -1;
  if (stop_after_ && (!stop_after_->owner || *stop_after_->owner == e.owner) &&
      (!stop_after_->name || *stop_after_->name == e.name)) {
    stopped_after_event_ = true;
    return RunStatus{RunStatus::kStopTime, now_};
  }
  return std::nullopt;
}

namespace {
// Throws the error for a model that broke the advance_to contract (out of line: the check
// itself runs at every step).
[[noreturn, gnu::noinline, gnu::cold]] void contract_broken(const ContinuousModel& m,
                                                            SimTime before, SimTime target) {
  throw NumericalError(m.name(), m.time().seconds(),
                       "continuous model broke the advance contract: asked for " + ns_text(target) +
                           " from " + ns_text(before) + ", now at " + ns_text(m.time()));
}
}  // namespace

// Enforces the advance_to contract, so a faulty model ends the run with a status instead of
// corrupting the clock.
void Kernel::advance_models(SimTime horizon) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    current_model_ = static_cast<std::int64_t>(i);
    watch_model_.store(current_model_, std::memory_order_release);
    ContinuousModel& m = *models_[i];
    const SimTime before = m.time();
    m.advance_to(horizon);
    if (m.time() != horizon) contract_broken(m, before, horizon);
  }
  current_model_ = -1;
  watch_model_.store(-1, std::memory_order_release);
}

}  // namespace skinsim::scheduler
