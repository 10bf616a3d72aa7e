// The five receivers of a run as one lazy continuous model, with the light the modules'
// LEDs send each other at circuit fidelity (cosim_parts.h, docs/cosim.md).
#include <utility>

#include "cosim_parts.h"

namespace skinsim::scheduler::cosim {

namespace hw = hardware_models;

SkinModel::SkinModel(const std::vector<hw::ReceiverModel>& receivers,
                     const hw::OpticsParams& optics)
    : held_(receivers.size()),
      photocurrent_a_(receivers.size(), 0.0),
      held_photocurrent_a_(receivers.size(), 0.0),
      detector_gain_(receivers.size(), 1.0),
      lamp_a_(receivers.size(), 0.0),
      lamp_ripple_a_(receivers.size(), 0.0),
      optics_(optics),
      foreign_a_(receivers.size(), std::vector<double>(receivers.size(), 0.0)),
      vco_offset_hz_(receivers.size(), 0.0) {
  for (const hw::ReceiverModel& m : receivers) {
    rx_.push_back(hw::make_receiver(m));
    base_.push_back(hw::receiver_input(optics_, 0.0));
    rx_.back()->set_input(base_.back());
    power_on_.push_back(rx_.back()->clone());
  }
  for (const auto& r : rx_) {
    auto* c = dynamic_cast<hw::CircuitReceiver*>(r.get());
    if (!c) {  // foreign light needs every receiver's pulse train
      circuit_.clear();
      break;
    }
    circuit_.push_back(c);
  }
}

hw::LitGroup SkinModel::group(const std::vector<hw::CircuitReceiver*>& rx) const {
  hw::LitGroup g{rx, foreign_a_, base_};
  for (std::size_t v = 0; v < rx.size(); ++v)
    for (double& a : g.foreign_a[v]) a *= detector_gain_[v];  // a faulty detector passes less
  return g;
}

void SkinModel::advance(int module) const {
  const double t_s = t_.seconds();
  if (lit_) {
    if (circuit_[static_cast<std::size_t>(module)]->time_s() < t_s)
      hw::advance_lit_together(group(circuit_), t_s);
    return;
  }
  hw::Receiver& r = *rx_.at(static_cast<std::size_t>(module));
  if (r.time_s() < t_s) r.advance_to(t_s);
}

void SkinModel::apply_input(int module) {
  const auto m = static_cast<std::size_t>(module);
  if (lit_)
    circuit_[m]->set_input(hw::lit_input(group(circuit_), m));
  else
    rx_[m]->set_input(base_[m]);
}

void SkinModel::set_foreign(int module, const std::vector<double>& photocurrent_a) {
  if (circuit_.empty()) return;
  const auto m = static_cast<std::size_t>(module);
  if (foreign_a_.at(m) == photocurrent_a) return;
  for (int i = 0; i < modules(); ++i) advance(i);  // the old light up to now
  foreign_a_[m] = photocurrent_a;
  foreign_a_[m][m] = 0.0;  // its own LED's light is its pulse photocurrent
  bool lit = false;
  for (const auto& row : foreign_a_)
    for (double a : row) lit = lit || a != 0.0;
  if (lit != lit_) {
    lit_ = lit;
    // Lit: every pulse from now on is logged (one lit now included); dark: every input
    // without foreign light.
    for (hw::CircuitReceiver* c : circuit_) c->set_pulse_log(lit);
    for (int i = 0; i < modules(); ++i) apply_input(i);
    if (lit) hw::advance_lit_together(group(circuit_), t_.seconds());  // prunes the logs
    return;
  }
  if (lit_) apply_input(module);
}

void SkinModel::set_vco_offset(int module, double offset_hz) {
  if (circuit_.empty()) return;  // the envelope has no VCO
  const auto m = static_cast<std::size_t>(module);
  if (vco_offset_hz_.at(m) == offset_hz) return;
  vco_offset_hz_[m] = offset_hz;
  advance(module);
  rx_[m]->set_vco_offset_hz(offset_hz);
}

void SkinModel::restart(int module) {
  const auto m = static_cast<std::size_t>(module);
  std::unique_ptr<hw::Receiver> r = power_on_.at(m)->clone();
  // Settled in the no-light input it started in: one closed-form step to now (envelope).
  if (r->time_s() < t_.seconds()) r->advance_to(t_.seconds());
  rx_[m] = std::move(r);
  if (!circuit_.empty()) circuit_[m] = dynamic_cast<hw::CircuitReceiver*>(rx_[m].get());
  const double current = photocurrent_a_[m];
  photocurrent_a_[m] = -1.0;  // force the present input onto the new receiver
  set_photocurrent(module, current, detector_gain_[m], lamp_a_[m], lamp_ripple_a_[m]);
}

const hw::Receiver& SkinModel::receiver(int module) const {
  advance(module);
  return *rx_.at(static_cast<std::size_t>(module));
}

std::unique_ptr<hw::Receiver> SkinModel::copy_at_time(int module) const {
  const auto m = static_cast<std::size_t>(module);
  if (lit_ && circuit_[m]->time_s() < t_.seconds()) {
    // The whole group copied and advanced together; the run's receivers are not touched.
    std::vector<std::unique_ptr<hw::Receiver>> copies;
    std::vector<hw::CircuitReceiver*> rx;
    for (const hw::CircuitReceiver* c : circuit_) {
      copies.push_back(c->clone());
      rx.push_back(static_cast<hw::CircuitReceiver*>(copies.back().get()));
    }
    hw::advance_lit_together(group(rx), t_.seconds());
    return std::move(copies[m]);
  }
  std::unique_ptr<hw::Receiver> r = rx_.at(m)->clone();
  if (r->time_s() < t_.seconds()) r->advance_to(t_.seconds());
  return r;
}

void SkinModel::hold_reference(int module) {
  const auto m = static_cast<std::size_t>(module);
  held_.at(m) = receiver(module).clone();
  held_photocurrent_a_[m] = photocurrent_a_[m];
}

const hw::Receiver* SkinModel::held_reference(int module) const {
  hw::Receiver* r = held_.at(static_cast<std::size_t>(module)).get();
  if (r && r->time_s() < t_.seconds()) r->advance_to(t_.seconds());
  return r;
}

bool SkinModel::input_changed_since_hold(int module) const {
  const auto m = static_cast<std::size_t>(module);
  return photocurrent_a_.at(m) != held_photocurrent_a_.at(m);
}

void SkinModel::set_photocurrent(int module, double photocurrent_a, double detector_gain,
                                 double lamp_a, double lamp_ripple_a) {
  const auto m = static_cast<std::size_t>(module);
  auto& current = photocurrent_a_.at(m);
  auto& gain = detector_gain_[m];
  // Unchanged input: keep the integrator's history.
  if (current == photocurrent_a && gain == detector_gain && lamp_a_[m] == lamp_a &&
      lamp_ripple_a_[m] == lamp_ripple_a)
    return;
  advance(module);  // the old input up to now
  current = photocurrent_a;
  gain = detector_gain;
  lamp_a_[m] = lamp_a;
  lamp_ripple_a_[m] = lamp_ripple_a;
  hw::ReceiverInput in = hw::receiver_input(optics_, photocurrent_a);
  in.ambient_a += lamp_a;  // a lamp's light passes the detector as the room's does
  in.ambient_ripple_a += lamp_ripple_a;
  if (detector_gain != 1.0) {  // a faulty detector passes this part of all its light
    in.pulse_photocurrent_a *= detector_gain;
    in.ambient_a *= detector_gain;
    in.ambient_ripple_a *= detector_gain;
  }
  base_[m] = std::move(in);
  apply_input(module);
}

}  // namespace skinsim::scheduler::cosim
