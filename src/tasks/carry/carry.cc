#include "tasks/carry/carry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.h"

namespace dlmsim::tasks::carry {
namespace {

// The leader's arc counts from this far round (the bar has started along it), rad.
constexpr double kArcStartRad = 2.0 * std::numbers::pi / 180.0;
// The hands-vs-bar-turn correlation samples every this many steps (10 ms at 1 kHz): the bar's
// yaw rate as a difference over that span.
constexpr long kTurnSampleSteps = 10;

}  // namespace

using grading::Criterion;

void InteractionLimits::Declare(Schema* k) {
  k->Number("grading.interaction_peak_n", &peak_n, 0.0, 1e4);
  k->Number("grading.interaction_rms_n", &rms_n, 0.0, 1e4);
  k->Number("grading.latch_by_s", &latch_by_s, 0.0, 3600.0);
}

void FollowerSettings::Declare(Schema* k) {
  world.Declare(k);
  interaction.Declare(k);
  k->Number("grading.follow_corr", &follow_corr, -1.0, 1.0);
  k->Number("grading.rotate_force_corr_max", &rotate_force_corr_max, -1.0, 1.0);
  k->Number("grading.translate_force_corr_min", &translate_force_corr_min, -1.0, 1.0);
}

void LeaderSettings::Declare(Schema* k) {
  world.Declare(k);
  interaction.Declare(k);
  k->Number("grading.arc_radius_m", &arc_radius_m, 0.1, 100.0);
  k->Number("grading.arc_deg", &arc_deg, -360.0, 360.0);
  k->Number("grading.path_rms_m", &path_rms_m, 0.0, 100.0);
  k->Number("grading.lead_p_share", &lead_p_share, 0.0, 1.0);
  k->Integer("grading.resets_min", &resets_min, 0, 1000);
  k->Number("grading.resisted_peak_n", &resisted_peak_n, 0.0, 1e4);
  k->Number("grading.hands_turn_corr_min", &hands_turn_corr_min, -1.0, 1.0);
}

std::unique_ptr<TaskSettings> MakeFollowerSettings() {
  return std::make_unique<SettingsOf<FollowerSettings, CarryTask>>("carry");
}
std::unique_ptr<TaskSettings> MakeLeaderSettings() {
  return std::make_unique<SettingsOf<LeaderSettings, CarryTask>>("carry");
}

CarryTask::CarryTask(const FollowerSettings& s, const TaskContext& c)
    : world_(s.world),
      interaction_(s.interaction),
      leader_(false),
      follow_corr_(s.follow_corr),
      rotate_force_corr_max_(s.rotate_force_corr_max),
      translate_force_corr_min_(s.translate_force_corr_min),
      common_(c.common),
      source_(c.scenario_file.empty() ? std::string("scenario") : c.scenario_file) {}

CarryTask::CarryTask(const LeaderSettings& s, const TaskContext& c)
    : world_(s.world),
      interaction_(s.interaction),
      leader_(true),
      arc_radius_m_(s.arc_radius_m),
      arc_deg_(s.arc_deg),
      path_rms_m_(s.path_rms_m),
      lead_p_share_(s.lead_p_share),
      resisted_peak_n_(s.resisted_peak_n),
      hands_turn_corr_min_(s.hands_turn_corr_min),
      resets_min_(s.resets_min),
      common_(c.common),
      source_(c.scenario_file.empty() ? std::string("scenario") : c.scenario_file) {}

void CarryTask::EditModel(mjModel* m, const world::SceneIndex& scene) {
  if (scene.bar_body < 0) {
    throw InputError(source_ + ": task: " + (leader_ ? "hrc_leader" : "hrc_follower") +
                     " needs a bar (expected world.scene: carry)");
  }
  EditBarModel(world_.bar, m, scene);
}

void CarryTask::PlaceState(const mjModel* m, mjData* d, const world::SceneIndex& scene) {
  PlaceBar(world_.bar, m, d, scene);
}

void CarryTask::Reset(const mjModel* m, const grading::RunIndices& ids) {
  upright_.Reset(m, ids);
  collaborator_.emplace(m, world_.bar, world_.collaborator, *ids.scene, *ids.robot);
  resists_ = world_.collaborator.mode == "follow" && world_.collaborator.resist_at_s >= 0.0;
}

void CarryTask::ObserveLead(const grading::StepView& v) {
  const double t = v.d->time, dt = v.m->opt.timestep;
  const bool d_mode = v.controller->u_s == Mode::kD;
  latched_s_ += dt;
  if (!d_mode) latched_p_s_ += dt;
  if (in_d_ && !d_mode) ++resets_;
  in_d_ = d_mode;
  if (turn_step_++ % kTurnSampleSteps != 0) return;
  const mjtNum* r = v.d->xmat + 9 * v.scene->bar_body;
  const double yaw = std::atan2(r[3], r[0]);
  if (last_bar_t_ >= 0.0 && t > last_bar_t_) {
    // Each hand's x in the torso frame: the x row of Rᵀ (hand − torso).
    const mjtNum* R = v.d->xmat + 9 * v.robot->torso_body;
    const mjtNum* o = v.d->xpos + 3 * v.robot->torso_body;
    double hx[2];
    for (int a = 0; a < 2; ++a) {
      const mjtNum* h = v.d->xpos + 3 * v.robot->hand_body[a];
      hx[a] = R[0] * (h[0] - o[0]) + R[3] * (h[1] - o[1]) + R[6] * (h[2] - o[2]);
    }
    const double rate = std::remainder(yaw - last_bar_yaw_, 2.0 * std::numbers::pi) / (t - last_bar_t_);
    hands_turn_.Add(hx[1] - hx[0], rate);  // right ahead of left turns the bar left (+)
  }
  last_bar_yaw_ = yaw;
  last_bar_t_ = t;
}

void CarryTask::Act(mjModel* m, mjData* d, double dt_s) { collaborator_->Step(m, d, dt_s); }

void CarryTask::OnLatch(const grading::StepView& v) {
  latched_ = true;
  latch_t_ = v.d->time;
  const mjtNum* r = v.d->xmat + 9 * v.scene->bar_body;
  const double n = std::max(1e-9, std::hypot(r[0], r[3]));
  axis_[0] = r[0] / n;
  axis_[1] = r[3] / n;
  const mjtNum* h = v.d->mocap_pos + 3 * v.scene->collaborator_mocap;
  hand0_[0] = h[0];
  hand0_[1] = h[1];
  base0_[0] = v.robot_pose.x_m;
  base0_[1] = v.robot_pose.y_m;
  // The arc: radius arc_radius_m through the bar's centre, tangent to the bar, turning left
  // for arc_deg > 0.
  const mjtNum* c = v.d->site_xpos + 3 * v.scene->bar_centre_site;
  const double side = arc_deg_ >= 0.0 ? 1.0 : -1.0;
  centre_[0] = c[0] - side * arc_radius_m_ * axis_[1];
  centre_[1] = c[1] + side * arc_radius_m_ * axis_[0];
  psi0_ = last_psi_ = std::atan2(c[1] - centre_[1], c[0] - centre_[0]);
}

void CarryTask::GripForcesX(const grading::StepView& v, double out_n[2]) const {
  // A connect constraint's three rows hold its force in world axes, on body1 (the hand: see
  // models/scene_carry.xml), the bar getting the opposite.
  const mjtNum* torso = v.d->xmat + 9 * v.robot->torso_body;
  for (int a = 0; a < 2; ++a) {
    out_n[a] = 0.0;
    for (int i = 0; i + 2 < v.d->nefc; ++i) {
      if (v.d->efc_type[i] != mjCNSTR_EQUALITY || v.d->efc_id[i] != v.scene->latch_eq[a]) continue;
      const mjtNum* f = v.d->efc_force + i;
      out_n[a] = torso[0] * f[0] + torso[3] * f[1] + torso[6] * f[2];  // x of Rᵀ f
      break;
    }
  }
}

void CarryTask::Observe(const grading::StepView& v) {
  const grading::TruePose& p = v.robot_pose;
  upright_.Observe(v);
  const world::SceneIndex& w = *v.scene;
  if (w.bar_body < 0) return;
  const double bar_z = v.d->site_xpos[3 * w.bar_centre_site + 2];
  if (!started_) {
    started_ = true;
    bar_z0_ = min_bar_z_ = bar_z;
  }
  min_bar_z_ = std::min(min_bar_z_, bar_z);
  const bool both = world::Latched(v.m, w);
  if (!latched_ && !released_ && both) OnLatch(v);
  if (latched_ && !both) {
    latched_ = false;
    released_ = true;
    release_t_ = v.d->time;
  }
  if (!latched_) return;

  // How far each hand is from its grip point on the bar (the latch's stretch).
  const mjtNum* bp = v.d->xpos + 3 * w.bar_body;
  const mjtNum* br = v.d->xmat + 9 * w.bar_body;
  for (int a = 0; a < 2; ++a) {
    const mjtNum* anchor = v.m->eq_data + mjNEQDATA * w.latch_eq[a] + 3;
    const mjtNum* hand = v.d->xpos + 3 * v.robot->hand_body[a];
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = bp[i] + br[3 * i] * anchor[0] + br[3 * i + 1] * anchor[1] + br[3 * i + 2] * anchor[2] - hand[i];
      d2 += e * e;
    }
    max_stretch_m_ = std::max(max_stretch_m_, std::sqrt(d2));
  }

  // The collaborator's push/pull: the horizontal part of its hand's force on the bar (the
  // vertical part is the weight it carries).
  const mjtNum* x = v.d->xfrc_applied + 6 * w.bar_body;
  const double f = std::hypot(x[0], x[1]);
  // While the collaborator resists, and until their arm has let go of what it held.
  if (collaborator_->Resisting(v.d->time, collaborator_->RelaxTime())) {
    ++resist_n_;
    if (f > resist_peak_n_) {
      resist_peak_n_ = f;
      resist_peak_t_ = v.d->time;
    }
  } else {
    ++n_;
    sum_f2_ += f * f;
    if (f > peak_n_) {
      peak_n_ = f;
      peak_t_ = v.d->time;
    }
  }
  sum_lift_n_ += x[2];

  if (leader_) ObserveLead(v);

  const mjtNum* h = v.d->mocap_pos + 3 * w.collaborator_mocap;
  const double a = axis_[0] * (h[0] - hand0_[0]) + axis_[1] * (h[1] - hand0_[1]);
  const double b = axis_[0] * (p.x_m - base0_[0]) + axis_[1] * (p.y_m - base0_[1]);
  follow_.Add(a, b);
  max_hand_travel_m_ = std::max(max_hand_travel_m_, std::abs(a));
  max_base_travel_m_ = std::max(max_base_travel_m_, std::abs(b));

  // Fig. 6B: the two grips' forces in the collaborator's windows (its scripted phases).
  const LeadPhase phase = collaborator_->Phase(v.d->time);
  if (phase == LeadPhase::kTranslate || phase == LeadPhase::kRotate) {
    double fx[2];
    GripForcesX(v, fx);
    (phase == LeadPhase::kRotate ? rotate_forces_ : translate_forces_).Add(fx[0], fx[1]);
  }
  if (phase == LeadPhase::kRotate && !rotation_started_) {
    rotation_started_ = true;
    rot_base0_[0] = p.x_m;
    rot_base0_[1] = p.y_m;
  }
  if (rotation_started_ && phase != LeadPhase::kNone) {
    rotate_base_travel_ = std::max(rotate_base_travel_, std::hypot(p.x_m - rot_base0_[0], p.y_m - rot_base0_[1]));
  }

  const mjtNum* c = v.d->site_xpos + 3 * w.bar_centre_site;
  const double psi = std::atan2(c[1] - centre_[1], c[0] - centre_[0]);
  swept_rad_ += std::remainder(psi - last_psi_, 2.0 * std::numbers::pi) * (arc_deg_ >= 0.0 ? 1.0 : -1.0);
  last_psi_ = psi;
  max_swept_rad_ = std::max(max_swept_rad_, swept_rad_);
  if (max_swept_rad_ >= kArcStartRad) {
    const double e = std::hypot(c[0] - centre_[0], c[1] - centre_[1]) - arc_radius_m_;
    ++path_n_;
    path_e2_ += e * e;
    path_max_m_ = std::max(path_max_m_, std::abs(e));
  }
}

void CarryTask::Finish(const control::RobotController& /*ctrl*/, grading::GradeReport* r) {
  char buf[200];
  const double kRadToDeg = 180.0 / std::numbers::pi;
  upright_.AddCriterion(common_, r);

  // Held: both hands latched in time and still latched at the end, the bar never dropped.
  const bool in_time = latch_t_ >= 0.0 && latch_t_ <= interaction_.latch_by_s;
  const double drop_m = bar_z0_ - min_bar_z_;
  const bool held = in_time && !released_ && drop_m < 0.15;
  Criterion bh{"bar_held",
               held,
               latch_t_,
               interaction_.latch_by_s,
               "s (latch time)",
               "",
               "when both hands latched onto the handles; fails also if a grip was pulled open or the bar dropped"};
  if (!held) {
    if (latch_t_ < 0.0) {
      std::snprintf(buf, sizeof(buf), "the hands never latched onto the handles");
    } else if (!in_time) {
      std::snprintf(buf, sizeof(buf), "latched only at t = %.2f s", latch_t_);
    } else if (released_) {
      std::snprintf(buf, sizeof(buf), "a grip was pulled open at t = %.2f s", release_t_);
    } else {
      std::snprintf(buf, sizeof(buf), "the bar dropped %.2f m", drop_m);
    }
    bh.reason = buf;
  }
  r->criteria.push_back(bh);

  const double rms = n_ ? std::sqrt(sum_f2_ / static_cast<double>(n_)) : 0.0;
  Criterion fp{"interaction_force_peak",
               n_ > 0 && peak_n_ <= interaction_.peak_n,
               peak_n_,
               interaction_.peak_n,
               "N",
               "",
               resists_ ? "largest horizontal force between the collaborator's hand and the bar after the latch, "
                          "while the collaborator does not resist"
                        : "largest horizontal force between the collaborator's hand and the bar after the latch"};
  if (!fp.pass) {
    std::snprintf(buf, sizeof(buf), "the collaborator's hand felt %.1f N at t = %.2f s", peak_n_, peak_t_);
    fp.reason = n_ ? buf : "never latched: no interaction to judge";
  }
  r->criteria.push_back(fp);
  Criterion fr{"interaction_force_rms",
               n_ > 0 && rms <= interaction_.rms_n,
               rms,
               interaction_.rms_n,
               "N",
               "",
               resists_ ? "RMS horizontal force between the collaborator's hand and the bar after the latch, while "
                          "the collaborator does not resist"
                        : "RMS horizontal force between the collaborator's hand and the bar after the latch"};
  if (!fr.pass) {
    std::snprintf(buf, sizeof(buf), "RMS %.2f N at the collaborator's hand while carrying", rms);
    fr.reason = n_ ? buf : "never latched: no interaction to judge";
  }
  r->criteria.push_back(fr);

  const double corr = follow_.R();
  const double path_rms = path_n_ ? std::sqrt(path_e2_ / static_cast<double>(path_n_)) : 0.0;
  const double swept_deg = max_swept_rad_ * kRadToDeg;
  if (!leader_) {
    Criterion bf{"base_follows",
                 n_ > 1 && corr >= follow_corr_,
                 corr,
                 follow_corr_,
                 "r (displacement)",
                 "",
                 "correlation of the base's and the collaborator's hand's displacements along the bar after the latch"};
    if (!bf.pass) {
      std::snprintf(buf, sizeof(buf), "base vs collaborator displacement correlation r = %.3f", corr);
      bf.reason = buf;
    }
    r->criteria.push_back(bf);

    const double rot_r = rotate_forces_.R(), trans_r = translate_forces_.R();
    Criterion ro{"grip_forces_opposed_rotating",
                 rotate_forces_.count() > 1 && rot_r <= rotate_force_corr_max_,
                 rot_r,
                 rotate_force_corr_max_,
                 "r (force x)",
                 "",
                 "correlation of the two grips' forces (x, torso frame) while the collaborator rotates the bar; "
                 "opposed in Fig. 6B"};
    if (!ro.pass) {
      std::snprintf(buf, sizeof(buf), "the grips' forces while the bar rotated correlate at r = %.3f", rot_r);
      ro.reason = rotate_forces_.count() > 1 ? buf : "the collaborator never rotated the bar";
    }
    r->criteria.push_back(ro);
    Criterion ts{"grip_forces_synchronized_translating",
                 translate_forces_.count() > 1 && trans_r >= translate_force_corr_min_,
                 trans_r,
                 translate_force_corr_min_,
                 "r (force x)",
                 "",
                 "correlation of the two grips' forces (x, torso frame) while the collaborator moves the bar along "
                 "its axis; synchronized in Fig. 6B"};
    if (!ts.pass) {
      std::snprintf(buf, sizeof(buf), "the grips' forces while the bar translated correlate at r = %.3f", trans_r);
      ts.reason = translate_forces_.count() > 1 ? buf : "the collaborator never moved the bar along its axis";
    }
    r->criteria.push_back(ts);
  } else {
    Criterion pe{"bar_path_error_rms",
                 path_n_ > 0 && path_rms <= path_rms_m_,
                 path_rms,
                 path_rms_m_,
                 "m",
                 "",
                 "RMS distance of the bar's centre from the intended arc once it is under way"};
    if (!pe.pass) {
      std::snprintf(buf, sizeof(buf), "the bar's centre was %.3f m RMS off the %.2f m arc", path_rms, arc_radius_m_);
      pe.reason = path_n_ ? buf : "the bar never started along the arc";
    }
    r->criteria.push_back(pe);
    const double want = std::abs(arc_deg_);
    Criterion ac{"arc_completed",
                 swept_deg >= want,
                 swept_deg,
                 want,
                 "deg",
                 "",
                 "how far round the intended arc the bar's centre went"};
    if (!ac.pass) {
      std::snprintf(buf, sizeof(buf), "the bar went %.1f° of the %.1f° arc", swept_deg, want);
      ac.reason = buf;
    }
    r->criteria.push_back(ac);
    const double p_share = latched_s_ > 0.0 ? latched_p_s_ / latched_s_ : 0.0;
    Criterion lp{"leads_in_p",
                 latched_s_ > 0.0 && p_share >= lead_p_share_,
                 p_share,
                 lead_p_share_,
                 "share of time",
                 "",
                 "share of the time after the latch in pi_s(P), the leader's stiff and precise mapping (§V-B)"};
    if (!lp.pass) {
      std::snprintf(buf, sizeof(buf), "pi_s(P) for %.0f%% of the time after the latch", 100.0 * p_share);
      lp.reason = latched_s_ > 0.0 ? buf : "never latched: no lead to judge";
    }
    r->criteria.push_back(lp);
    const double turn_r = hands_turn_.R();
    Criterion ht{"bar_turned_by_hands",
                 hands_turn_.count() > 1 && turn_r >= hands_turn_corr_min_,
                 turn_r,
                 hands_turn_corr_min_,
                 "r (hands x)",
                 "",
                 "correlation of the right hand's x minus the left's (torso frame) with the bar's yaw rate after the "
                 "latch: the bar turned by pulling one hand back and pushing the other forward (Fig. 6D)"};
    if (!ht.pass) {
      std::snprintf(buf, sizeof(buf), "the hands' x difference and the bar's yaw rate correlate at r = %.3f", turn_r);
      ht.reason = hands_turn_.count() > 1 ? buf : "never latched: no lead to judge";
    }
    r->criteria.push_back(ht);
    if (resists_) {
      Criterion rs{"resets_in_d",
                   resets_ >= resets_min_,
                   static_cast<double>(resets_),
                   static_cast<double>(resets_min_),
                   "resets",
                   "",
                   "times the leader went to pi_s(D) and back to P after the latch: the reset of §V-B when the "
                   "collaborator resists"};
      if (!rs.pass) {
        std::snprintf(buf, sizeof(buf), "%d reset(s) in pi_s(D) after the latch", resets_);
        rs.reason = buf;
      }
      r->criteria.push_back(rs);
      Criterion rp{"resisted_force_peak",
                   resist_n_ > 0 && resist_peak_n_ <= resisted_peak_n_,
                   resist_peak_n_,
                   resisted_peak_n_,
                   "N",
                   "",
                   "largest horizontal force at the collaborator's hand while they resist (and their arm lets go "
                   "after): the leader gives way rather than pushing through"};
      if (!rp.pass) {
        std::snprintf(buf, sizeof(buf), "the resisting collaborator's hand felt %.1f N at t = %.2f s", resist_peak_n_,
                      resist_peak_t_);
        rp.reason = resist_n_ > 0 ? buf : "the collaborator never resisted while latched";
      }
      r->criteria.push_back(rp);
    }
  }
  r->metrics.emplace_back("latch_time_s", latch_t_);
  r->metrics.emplace_back("interaction_force_peak_n", peak_n_);
  r->metrics.emplace_back("interaction_force_peak_t_s", peak_t_);
  r->metrics.emplace_back("interaction_force_rms_n", rms);
  const long all_n = n_ + resist_n_;
  r->metrics.emplace_back("collaborator_lift_mean_n", all_n ? sum_lift_n_ / static_cast<double>(all_n) : 0.0);
  r->metrics.emplace_back("max_latch_stretch_m", max_stretch_m_);
  r->metrics.emplace_back("bar_drop_m", drop_m);
  r->metrics.emplace_back("follow_correlation", corr);
  r->metrics.emplace_back("collaborator_travel_m", max_hand_travel_m_);
  r->metrics.emplace_back("base_travel_m", max_base_travel_m_);
  if (!leader_) {  // the collaborator's scripted windows exist only when it leads
    r->metrics.emplace_back("grip_force_corr_rotating", rotate_forces_.R());
    r->metrics.emplace_back("grip_force_corr_translating", translate_forces_.R());
    r->metrics.emplace_back("base_travel_rotating_m", rotate_base_travel_);
  }
  if (leader_) {
    r->metrics.emplace_back("lead_p_share", latched_s_ > 0.0 ? latched_p_s_ / latched_s_ : 0.0);
    r->metrics.emplace_back("lead_resets_in_d", resets_);
    r->metrics.emplace_back("hands_turn_corr", hands_turn_.R());
  }
  if (resists_) {
    r->metrics.emplace_back("resisted_force_peak_n", resist_peak_n_);
    r->metrics.emplace_back("resisted_force_peak_t_s", resist_peak_t_);
  }
  r->metrics.emplace_back("arc_swept_deg", swept_deg);
  r->metrics.emplace_back("bar_path_error_rms_m", path_rms);
  r->metrics.emplace_back("bar_path_error_max_m", path_max_m_);
  r->metrics.emplace_back("max_abs_pitch_rad", upright_.max_pitch_rad());
}

}  // namespace dlmsim::tasks::carry
