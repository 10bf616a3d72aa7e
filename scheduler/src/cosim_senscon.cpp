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
#include "cosim_run.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/scheduler/compiled_model.h"

namespace skinsim::scheduler::cosim {

// Starts poll entry poll_index_ at t: a new address begins with its select byte.
void Run::senscon_begin_entry(SimTime t) {
  const controller::PollEntry& e = poll_[poll_index_];
  if (poll_index_ == 0) {
    if (result_.polls > 0) result_.max_poll_time = std::max(result_.max_poll_time, t - poll_start_);
    poll_start_ = t;
    ++result_.polls;
  }
  if (e.address_change || e.pair != current_address_) {
    const SimTime latch = t + (*senscon_cost_)("port_write");
    kernel_.schedule(latch, kPrioComputers, senscon_owner_, "senscon.select",
                     [this] { senscon_select_latched(); });
  } else {
    senscon_start_sample(t);
  }
}

// The select byte is on the bus: all modules switch to the new pair.
void Run::senscon_select_latched() {
  const SimTime now = kernel_.now();
  const controller::PollEntry& e = poll_[poll_index_];
  const auto w =
      interface_.write(interface_state_, now, controller::select_byte(e.module, e.pair, false));
  current_address_ = w.fields.pair;
  const models::JointAngles q = true_angles();
  for (int m = 0; m < skin_->modules(); ++m)
    skin_->set_photocurrent(m, optics_->photocurrent_a(m, current_address_, q));
  if (held_reference_)
    for (int m = 0; m < skin_->modules(); ++m) skin_->hold_reference(m);
  if (rec_) vcd_change(now, rec_->mux_addr, static_cast<std::uint64_t>(current_address_));
  dwell_end_ = now + SimTime::from_seconds(sc_.controller.senscon.dwell_s);
  committing_.swap(pending_);
  pending_.clear();
  commit_index_ = 0;
  senscon_commit_next();
}

// Commits the next tangent record of the previous address, or waits out the dwell.
void Run::senscon_commit_next() {
  const SimTime now = kernel_.now();
  if (commit_index_ < committing_.size()) {
    const SimTime done = now + (*senscon_cost_)("tangent") + (*senscon_cost_)("shm_write");
    kernel_.schedule(done, kPrioComputers, senscon_owner_, "senscon.shm_commit", [this] {
      const Pending& p = committing_[commit_index_++];
      senscon_->process_and_write(p.entry, p.code, position_register_, kernel_.now(), shm_);
      senscon_commit_next();
    });
    return;
  }
  senscon_start_sample(std::max(now, dwell_end_));
}

// Writes the start byte for the current entry at t; the ADC samples when it is on the bus.
void Run::senscon_start_sample(SimTime t) {
  const SimTime edge = t + (*senscon_cost_)("port_write");
  kernel_.schedule(edge, kPrioComputers, senscon_owner_, "senscon.adc_start",
                   [this] { senscon_adc_start(); });
}

// Rising edge of the start bit: sample the selected module's analog out.
void Run::senscon_adc_start() {
  const SimTime now = kernel_.now();
  const controller::PollEntry& e = poll_[poll_index_];
  // Bring bit 7 low first (in the same write cycle) so this write is a rising edge.
  interface_.write(interface_state_, now, controller::select_byte(e.module, e.pair, false));
  const auto w = interface_.write(interface_state_, now, e.select_byte);
  const auto& rx = skin_->receiver(e.module);
  const hardware_models::AdcSample s =
      interface_.convert(interface_state_, now, w, rx.analog_out_v(), rx.settled_analog_out_v());
  const bool sensing = senscon_->calibration().distance_m(s.code).has_value();
  std::optional<HeldSample> held;
  if (const hardware_models::Receiver* h =
          held_reference_ ? skin_->held_reference(e.module) : nullptr) {
    const double lsb_v =
        sc_.hardware.adc.vref_v / static_cast<double>(std::int64_t{1} << sc_.hardware.adc.bits);
    held = HeldSample{h->analog_out_v(), (h->analog_out_v() - h->settled_analog_out_v()) / lsb_v,
                      skin_->input_changed_since_hold(e.module)};
  }
  record_sample(s, sensing, held);
  if (options_.optics_check) check_optics(e.module, rx.settled_analog_out_v());
  if (rec_) {
    vcd_change(now, rec_->module_select, static_cast<std::uint64_t>(e.module));
    vcd_change(now, rec_->adc_busy, 1);
    rec_->busy_falls_at = s.ready;  // written before the next later change
    record_digital(now);
  }
  const SimTime read_done = s.ready + (*senscon_cost_)("port_read");
  kernel_.schedule(read_done, kPrioComputers, senscon_owner_, "senscon.adc_read",
                   [this] { senscon_adc_read(); });
}

// The byte is read; after the table look-up the next entry begins.
void Run::senscon_adc_read() {
  const SimTime now = kernel_.now();
  const hardware_models::ReadResult r = interface_.read(interface_state_, now);
  pending_.push_back({poll_[poll_index_], r.code});
  const SimTime lookup_done = now + (*senscon_cost_)("table_lookup");
  poll_index_ = (poll_index_ + 1) % poll_.size();
  senscon_begin_entry(lookup_done);
}

// Check mode: how far the sampled module's settled output is from the exact input's.
void Run::check_optics(int module, double settled_v) {
  const double exact_a = optics_->exact_photocurrent_a(module, current_address_, true_angles());
  const hardware_models::ReceiverModel& rx =
      model_->hardware->receivers[static_cast<std::size_t>(module)];
  const double exact_v = hardware_models::envelope::settled_analog_out_v(
      *rx.tables, rx.params, exact_a, sc_.hardware.optics.ambient_dc_a);
  const double lsb_v = sc_.hardware.adc.vref_v / static_cast<double>(1 << sc_.hardware.adc.bits);
  const double err = std::abs(settled_v - exact_v) / lsb_v;
  auto& st = result_.samples;
  st.optics_max_error_counts = std::max(st.optics_max_error_counts, err);
  st.optics_mean_error_counts += err;  // divided by the sample count at the end
  if (err > 2.0) ++st.optics_samples_over_2_counts;
}

}  // namespace skinsim::scheduler::cosim
