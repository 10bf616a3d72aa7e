// Senscon's poll as a sequential program on the kernel. One pass over a pair address:
//
//   write select byte (pair p, start bit clear)            port_write
//     -> the address is latched: every module's mux switches to pair p
//   for each sample read at the previous address:          tangent + shm_write each
//     compute its local tangent at the position register, commit its record
//   wait until the dwell has elapsed since the latch
//   for each module m of the entries at this address:
//     write start byte (p, m, start)                       port_write
//       -> the ADC samples module m's analog out (rising edge of bit 7)
//     wait the conversion, read the byte                   conversion + port_read
//     convert the code to a distance                       table_lookup
// The tangents of an address are computed during the next address's dwell, as in the cost
// model's poll budget (hardware_models/cpu_cost.h), so the dwell hides them.
#include "senscon_process.h"

#include <algorithm>
#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver_model.h"

namespace skinsim::scheduler::cosim {

SensconProcess::SensconProcess(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc,
                               const CosimOptions& options, const hardware_models::CostModel& costs,
                               Plant& plant, Buses& buses, CosimResult& report)
    : kernel_(kernel),
      owner_(owner),
      sc_(sc),
      plant_(plant),
      buses_(buses),
      report_(report),
      held_reference_(options.held_reference),
      optics_check_(options.optics_check),
      cost_(costs, sc.sim.cost_mode, Rng(sc.sim.seed, "senscon-costs")),
      interface_(sc.hardware.adc, sc.hardware.layout.modules, sc.hardware.layout.pairs_per_module),
      program_(sc.controller.senscon, sc.controller.planner,
               sensor_map_from_layout(plant.optics.layout()),
               range_calibration_from(plant.calibration, sc.controller.senscon,
                                      units::in_to_m(sc.hardware.optics.detection_distance_in))),
      poll_(controller::make_poll_schedule(sc.controller.senscon)) {
  if (poll_.empty()) throw InputError("controller.senscon: the poll schedule is empty");
  pair_samples_.resize(
      static_cast<std::size_t>(sc.hardware.layout.modules * sc.hardware.layout.pairs_per_module));
  report_.samples.held_reference = held_reference_;
}

void SensconProcess::start() {
  kernel_.schedule(sc_.computers.senscon.phase, kPrioComputers, owner_, "senscon.poll_start",
                   [this] { begin_entry(kernel_.now()); });
}

// Starts poll entry poll_index_ at t: a new address begins with its select byte.
void SensconProcess::begin_entry(SimTime t) {
  const controller::PollEntry& e = poll_[poll_index_];
  if (poll_index_ == 0) {
    if (report_.polls > 0) {
      last_poll_time_ = t - poll_start_;
      report_.max_poll_time = std::max(report_.max_poll_time, last_poll_time_);
    }
    poll_start_ = t;
    ++report_.polls;
  }
  if (e.address_change || e.pair != buses_.mux_address) {
    const SimTime latch = t + cost_("port_write");
    kernel_.schedule(latch, kPrioComputers, owner_, "senscon.select", [this] { select_latched(); });
  } else {
    start_sample(t);
  }
}

// The select byte is on the bus: all modules switch to the new pair.
void SensconProcess::select_latched() {
  const SimTime now = kernel_.now();
  const controller::PollEntry& e = poll_[poll_index_];
  const std::uint8_t byte = bus_byte(controller::select_byte(e.module, e.pair, false), now);
  const auto w = interface_.write(interface_state_, now, byte);
  buses_.mux_address = w.fields.pair;
  if (traces_) traces_->select_byte(now, byte);
  SkinModel& skin = plant_.skin;
  const models::JointAngles q = plant_.true_angles();
  for (int m = 0; m < skin.modules(); ++m) plant_.light(m, buses_.mux_address, q, 0.0, now);
  if (held_reference_)
    for (int m = 0; m < skin.modules(); ++m) skin.hold_reference(m);
  if (traces_) traces_->mux_address(now, buses_.mux_address);
  dwell_end_ = now + SimTime::from_seconds(sc_.controller.senscon.dwell_s);
  committing_.swap(pending_);
  pending_.clear();
  commit_index_ = 0;
  commit_next();
}

// The byte the interface latches for `byte` written at t (a stuck select bit).
std::uint8_t SensconProcess::bus_byte(std::uint8_t byte, SimTime t) {
  return faults_ ? faults_->select_byte(byte, t) : byte;
}

// A select fault's window opened between latch and start: every module to the new pair.
void SensconProcess::relight_all(int pair) {
  const SimTime now = kernel_.now();
  buses_.mux_address = pair;
  const models::JointAngles q = plant_.true_angles();
  for (int m = 0; m < plant_.skin.modules(); ++m) plant_.light(m, pair, q, 0.0, now);
  if (traces_) traces_->mux_address(now, pair);
}

// Commits the next tangent record of the previous address, or waits out the dwell.
void SensconProcess::commit_next() {
  const SimTime now = kernel_.now();
  if (commit_index_ < committing_.size()) {
    const SimTime done = now + cost_("tangent") + cost_("shm_write");
    kernel_.schedule(done, kPrioComputers, owner_, "senscon.shm_commit", [this] {
      const Pending& p = committing_[commit_index_++];
      program_.process_and_write(p.entry, p.code, buses_.position_register, kernel_.now(),
                                 buses_.shm);
      commit_next();
    });
    return;
  }
  start_sample(std::max(now, dwell_end_));
}

// Writes the start byte for the current entry at t; the ADC samples when it is on the bus.
void SensconProcess::start_sample(SimTime t) {
  const SimTime edge = t + cost_("port_write");
  kernel_.schedule(edge, kPrioComputers, owner_, "senscon.adc_start", [this] { adc_start(); });
}

// Rising edge of the start bit: sample the selected module's analog out.
void SensconProcess::adc_start() {
  const SimTime now = kernel_.now();
  const controller::PollEntry& e = poll_[poll_index_];
  // Bring bit 7 low first (in the same write cycle) so this write is a rising edge.
  interface_.write(interface_state_, now,
                   bus_byte(controller::select_byte(e.module, e.pair, false), now));
  const std::uint8_t start = bus_byte(e.select_byte, now);
  const auto w = interface_.write(interface_state_, now, start);
  if (traces_) traces_->select_byte(now, start);
  if (!w.starts_conversion) {  // a stuck start bit: no edge, the ADC keeps its last byte
    if (report_.stale_adc_reads++ == 0) report_.first_stale_adc_read = now;
    const SimTime read_done = now + interface_.adc().conversion_time() + cost_("port_read");
    kernel_.schedule(read_done, kPrioComputers, owner_, "senscon.adc_read", [this] { adc_read(); });
    return;
  }
  // The module and pair the bus selected: the polled ones unless a select bit is stuck.
  const int module = w.module >= 0 ? w.module : e.module;
  if (faults_ && w.fields.pair != buses_.mux_address) relight_all(w.fields.pair);
  if (faults_ && faults_->module_in_reset(module, now)) plant_.skin.restart(module);
  const auto& rx = plant_.skin.receiver(module);
  hardware_models::AdcSample s =
      interface_.convert(interface_state_, now, w, rx.analog_out_v(), rx.settled_analog_out_v());
  if (faults_) {  // the faulty ADC gives this byte to Senscon and to the trace
    faults_->note_sample(e.module, e.pair, now);
    const int converted = s.code;  // what a sound converter gives for s.voltage_v
    s.code = faults_->adc_byte(s.code, now);
    if (interface_state_.pending) interface_state_.pending->code = s.code;
    if (std::abs(s.code - converted) > 1)
      report_.adc_mismatch.note(
          now, "module " + std::to_string(s.module) + " pair " + std::to_string(s.pair) +
                   " sampled " + std::to_string(s.voltage_v) + " V, a conversion to code " +
                   std::to_string(converted) + ", and gave the byte " + std::to_string(s.code));
  }
  if (w.module != e.module || w.fields.pair != e.pair)
    report_.select_mismatch.note(now, "the poll table's module " + std::to_string(e.module) +
                                          " pair " + std::to_string(e.pair) +
                                          " was sampled as module " + std::to_string(w.module) +
                                          " pair " + std::to_string(w.fields.pair));
  const bool sensing = program_.calibration().distance_m(s.code).has_value();
  std::optional<HeldSample> held;
  if (const hardware_models::Receiver* h =
          held_reference_ ? plant_.skin.held_reference(e.module) : nullptr) {
    held = HeldSample{h->analog_out_v(),
                      (h->analog_out_v() - h->settled_analog_out_v()) / interface_.adc().lsb_v(),
                      plant_.skin.input_changed_since_hold(e.module)};
  }
  note_sample(s, sensing, held);
  if (optics_check_) check_optics(module, rx.settled_analog_out_v());
  if (traces_) traces_->conversion(now, e.module, s.ready);
  const SimTime read_done = s.ready + cost_("port_read");
  kernel_.schedule(read_done, kPrioComputers, owner_, "senscon.adc_read", [this] { adc_read(); });
}

// The byte is read; after the table look-up the next entry begins.
void SensconProcess::adc_read() {
  const SimTime now = kernel_.now();
  const hardware_models::ReadResult r = interface_.read(interface_state_, now);
  if (!r.complete && report_.stale_adc_reads++ == 0) report_.first_stale_adc_read = now;
  pending_.push_back({poll_[poll_index_], r.code});
  const SimTime lookup_done = now + cost_("table_lookup");
  poll_index_ = (poll_index_ + 1) % poll_.size();
  begin_entry(lookup_done);
}

void SensconProcess::note_sample(const hardware_models::AdcSample& smp, bool sensing,
                                 const std::optional<HeldSample>& held) {
  auto& st = report_.samples;
  ++st.samples;
  if (sensing) ++st.sensing_samples;
  const int pairs = sc_.hardware.layout.pairs_per_module;
  if (smp.module >= 0 && smp.pair >= 0 && smp.pair < pairs) {
    const auto i = static_cast<std::size_t>(smp.module * pairs + smp.pair);
    if (i < pair_samples_.size()) {
      PairProbe& p = pair_samples_[i];
      ++p.samples;
      p.time = smp.time;
      p.code = smp.code;
      p.settled_code = smp.settled_code;
      p.sampled_v = smp.voltage_v;
      p.sensing = sensing;
    }
  }
  const double err = std::abs(smp.error_counts);
  st.max_error_counts = std::max(st.max_error_counts, err);
  sample_error_sum_ += err;
  if (held) {
    st.held_max_error_counts = std::max(st.held_max_error_counts, std::abs(held->error_counts));
    if (held->input_changed) ++st.input_changed_samples;
  }
  if (traces_) traces_->sample(smp, sensing, held);
}

// Check mode: how far the sampled module's settled output is from the exact input's.
void SensconProcess::check_optics(int module, double settled_v) {
  const double exact_a =
      plant_.optics.exact_photocurrent_a(module, buses_.mux_address, plant_.true_angles());
  const hardware_models::ReceiverModel& rx =
      plant_.model->hardware->receivers[static_cast<std::size_t>(module)];
  const double exact_v = hardware_models::envelope::settled_analog_out_v(
      *rx.tables, rx.params, exact_a, sc_.hardware.optics.ambient_dc_a);
  const double err = std::abs(settled_v - exact_v) / interface_.adc().lsb_v();
  auto& st = report_.samples;
  st.optics_max_error_counts = std::max(st.optics_max_error_counts, err);
  st.optics_mean_error_counts += err;  // divided by the sample count in finish()
  if (err > 2.0) ++st.optics_samples_over_2_counts;
}

void SensconProcess::finish() {
  auto& st = report_.samples;
  if (st.samples > 0) {
    const double n = static_cast<double>(st.samples);
    st.mean_error_counts = sample_error_sum_ / n;
    st.optics_mean_error_counts /= n;
  }
  st.optics_evaluations = plant_.optics.evaluations();
  st.optics_reuses = plant_.optics.reuses();
}

}  // namespace skinsim::scheduler::cosim
