#pragma once
// A blade section driven through the indicial model in rotor variables (azimuth psi, model
// units), for a time-marching solver.
//
// Reduced time: over an azimuth step dpsi the section travels ds = 2 U dpsi / (c/R) semi-chords,
// and a pitch rate d theta / d psi becomes d theta / ds = (d theta / d psi) (c/R) / (2 U).
//
// Reverse flow (FlowAngles::reversed, or u_t <= 0): the indicial model describes flow from the
// leading edge, so its memory is bypassed: the state is held at the steady state of the input with
// alpha clamped to [-pi/2, pi/2], so leaving the region starts from rest without an impulse. The
// loads are the quasi-steady reverse-flow loads (quasi_steady.hpp) where the wind meets the
// trailing edge first (|alpha| > 90 deg), and the model's static ones (the steady state's) where
// u_t <= 0 but, pitched nose up, the section still meets it leading edge first: both fade out at
// 90 deg, so the loads are continuous there and at u_t = 0 (docs/aerodynamics.md).
#include "rotorstudio/aero/indicial_model.hpp"
#include "rotorstudio/aero/section_flow.hpp"
#include "rotorstudio/aero/section_loads.hpp"

namespace rotorstudio::aero {

// Semi-chords travelled in dpsi at speed U (chord = c/R).
double semiChordsTravelled(double speed, double dpsi, double chord);

// Whether the memory is bypassed (reset, no share of the loads) at this flow: reverse flow or
// u_t <= 0 (above). The one rule for every user of the indicial memory.
bool bypassesMemory(const SectionFlow& flow, const FlowAngles& angles);

// The memory update of unsteadySectionLoads alone: advances state over dpsi to `flow` (the flow at
// the new azimuth, `angles` = flowAngles(flow)), with pitch_rate = d theta / d psi there, and
// returns the step's gains (IndicialModel::memoryStep). In reverse flow, where the state is reset,
// all its decays and gains are zero and `reset` is set (the memory forgets the past there). With
// SeparationLag::kDeferred the separation point is left to the caller
// (IndicialModel::advanceLinear; a reset still sets it to its steady value).
enum class SeparationLag { kAdvance, kDeferred };
MemoryStep advanceSectionMemory(const IndicialModel& model, const SectionScaling& scaling,
                                const SectionFlow& flow, const FlowAngles& angles,
                                double pitch_rate, double dpsi, IndicialState& state,
                                SeparationLag separation = SeparationLag::kAdvance);

// The same step with the section's loads: returns the loads per unit span at the new azimuth
// (section_loads.hpp); `step`, when given, receives the step's gains.
SectionLoads unsteadySectionLoads(const IndicialModel& model, const SectionScaling& scaling,
                                  const SectionFlow& flow, double pitch_rate, double dpsi,
                                  IndicialState& state, MemoryStep* step = nullptr);

}  // namespace rotorstudio::aero
