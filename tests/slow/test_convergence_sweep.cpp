// Issue 35 item 6 (docs/validation.md, "Breaking it"): a coarse sweep of blades and flight
// conditions, every evaluation from rest. The preset with EIy, EIz and GJ times 0.3, 1, 10 and
// 100, cantilevered or flap-hinged at 0.04 R, 4 or 12 modes, advance ratio 0 or 0.4, CT/sigma
// 0.04 or 0.12 (propulsive trim): 64 evaluations, 16 s in Release on the 2-core development
// machine. Before the axial modes left the response basis and the FET's natural monotonicity
// test, 18 of the 64 failed ("did not converge at the start", trims cycling, FET iteration caps),
// all at stiffness 10 and 100. Then 3 failed, all at stiffness 100, mu 0.4, CT/sigma 0.12: the
// cantilevered blade's trim (4 and 12 modes) cycled at a fold of the trimmed thrust, which the
// continuation in stiffness crosses (StiffBlades.ATrimThatFoldsConvergesByTheContinuation-
// InStiffness), and the flap-hinged blade with 4 modes failed in a response solve of its 12th
// trim step, a torsion mode at 36.7 /rev with no damping from the air there, which the
// continuation in structural damping crosses (StiffBlades.AResponseThatFailsConvergesByThe-
// ContinuationInDamping). Every point must converge now.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/study/study_spec.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

TEST(ConvergenceSweep, EveryPointConverges) {
  int converged = 0, most_iterations = 0;
  std::ostringstream failures;
  for (const double stiffness : {0.3, 1.0, 10.0, 100.0}) {
    for (const bool hinged : {false, true}) {
      for (const int modes : {4, 12}) {
        for (const double mu : {0.0, 0.4}) {
          for (const double ct_over_sigma : {0.04, 0.12}) {
            model::RotorSpec rotor = test::baselineRotor();
            for (auto& s : rotor.sections) {
              s.EIy *= stiffness;
              s.EIz *= stiffness;
              s.GJ *= stiffness;
            }
            if (hinged) {
              rotor.root.type = model::RootType::FlapHinge;
              rotor.root.offset = 0.04;
            }
            rotor.analysis.modes = modes;
            rotor.flight.advance_ratio = mu;
            rotor.flight.ct_over_sigma = ct_over_sigma;
            if (mu > 0.0)  // the rotor file's advice: the root segment ends at mu
              rotor.analysis.aero_root_segment_end = mu;
            const auto e = aeroelastic::evaluateRotor(rotor);
            if (e.converged) {
              ++converged;
              most_iterations = std::max(most_iterations, e.response_iterations);
              continue;
            }
            std::ostringstream point;
            point << "stiffness x" << stiffness << (hinged ? " hinged" : " cantilever") << ", "
                  << modes << " modes, mu " << mu << ", CT/sigma " << ct_over_sigma << ": "
                  << e.failure << "\n";
            std::cout << point.str();
            failures << point.str();
          }
        }
      }
    }
  }
  std::cout << converged << " of 64 converged, in at most " << most_iterations
            << " response iterations\n";
  EXPECT_EQ(failures.str(), "");
  EXPECT_EQ(converged, 64);
  // A study's default budget cuts none of these evaluations from rest.
  EXPECT_LE(most_iterations, study::EvaluationBudgetSpec{}.response_iterations);
}
