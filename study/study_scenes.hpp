// The three kinds of scene the accuracy study compares integrators on: smooth
// (no contact, an analytic solution), contact-rich (a cube dropped on the
// ground) and a walking robot, whose error is what evolution measures.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/model_spec.hpp"

namespace springbok::study {

enum class ErrorMeasure {
  trajectory,     // max over sample times and nodes of the position error [m]
  displacement,   // |horizontal COM displacement - reference| at the end [m]
};

struct StudyScene {
  std::string name;
  std::string description;
  ModelSpec spec;            // physics as written; its sim.dt is where its damping is defined
  ErrorMeasure measure = ErrorMeasure::trajectory;
  bool analytic = false;     // the reference is the exact solution (two_masses only)
  double scale = 1.0;        // size of the measured quantity, for "no accuracy left" [m]
};

// Two masses (0.1 and 0.3 kg) on one k = 10,000 N/m spring, stretched 1 cm,
// no gravity: x(t) is known exactly and omega = sqrt(k / mu) = 365 rad/s.
StudyScene two_masses_scene(double duration);

// The notes' cube (0.8 kg, k = 10,000) dropped from 0.2 m onto the notes'
// ground (K_G = 1e5, mu_s = 1, mu_k = 0.8, damping 0.999 per 1e-4 s).
StudyScene dropped_cube_scene(double duration);

// A walking robot (the walking cube's masses, springs and physics) over `duration`.
StudyScene walking_scene(const ModelSpec& walker, double duration, std::string name = "walking_cube");

// Positions of the two masses at time t, exactly: the relative coordinate
// oscillates about the rest length, the centre of mass stays put.
// Returns x of mass 0 and of mass 1 (y and z never change) [m].
std::array<double, 2> two_masses_exact(const ModelSpec& spec, double t);

}  // namespace springbok::study
