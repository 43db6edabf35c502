// Haptic feedback to the operator (paper Eq. 4): the sagittal force that pulls the
// operator's DCM toward the robot's, saturated at the HMI's limits.
#ifndef DLMSIM_CONTROL_FEEDBACK_H_
#define DLMSIM_CONTROL_FEEDBACK_H_

namespace dlmsim::control {

struct FeedbackParams {
  double gamma_h_n = 85.0 * 9.81;  // γ_H = m_H g
  double gamma_r_n = 12.6 * 9.81;  // γ_R = m_R g
  // Scales the DCM term (0 turns the force off). Negative flips its sign: §V-C's text writes
  // the carry's force as (γ_H/γ_R)(ξ_H − ξ_R), the opposite of Eq. 4 (docs/carry_notes.md).
  double force_gain = 1.0;
  bool contact_term = false;     // the (γ_H/γ_R) F_xR^ext term; the paper set it to 0
  double force_limit_n = 400.0;  // HMI hard limits
  double moment_limit_nm = 20.0;
};

// Eq. 4: F_xH = γ_H (ξ_R − ξ_H) + (γ_H/γ_R) F_xR^ext, + pushes the operator forward: it pulls
// the operator's DCM toward the robot's, in both sagittal modes (in P it also damps the
// operator's sway, which would otherwise integrate into x_des).
double SagittalFeedbackForce(const FeedbackParams& p, double xi_r, double xi_h, double f_ext_x_n);

double Saturate(double v, double limit);

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_FEEDBACK_H_
