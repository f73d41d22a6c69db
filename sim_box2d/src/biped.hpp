// SPDX-License-Identifier: Apache-2.0
// The planar 5-link biped of Nakanishi et al. 2004 (Table I) in Box2D 2.4.
//
// Links: torso (link 3), thighs (2, 4), shanks (1, 5) with a round foot at
// each shank end. Frames: x forward, y up; a link at body angle 0 hangs
// straight down from its proximal joint, and a positive body angle swings its
// lower end forward.
//
// Joint angles in the robot convention the controller expects (cpg_sensors):
//   hip  q = torso angle - thigh angle   (thigh forward of the torso is q < 0)
//   knee q = thigh angle - shank angle   (knee flexion, shank behind the thigh, q > 0)
// With the controller's sign (hip -1, knee +1, the paper's footnote 3) the
// human hip flexion (+) therefore moves the thigh forward and the human knee
// flexion (+) bends the knee. A positive torque drives its q up.
//
// Units: Box2D works in world units of 1/scale metre (the robot is simulated
// `scale` times larger, gravity scaled by the same factor, so time and masses
// are unchanged and the motion is identical in metres). The reason is Box2D
// 2.4's compiled-in length tolerances: b2_linearSlop = 5 mm and the polygon
// skin 10 mm, too large for a 0.4 m robot with a 10 mm foot. At scale 10 they
// become 0.5 mm and 1 mm. All values passed in and out of this class are SI.
#pragma once

#include <box2d/box2d.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace cpgsim
{

/// Robot and world parameters (SI units).
struct BipedParams
{
    double m_torso = 1.0, m_thigh = 0.43, m_shank = 0.05;           ///< Table I [kg]
    double l_torso = 0.01, l_thigh = 0.2, l_shank = 0.2;            ///< Table I [m]
    double I_torso = 4.33e-4, I_thigh = 4.29e-4, I_shank = 1.75e-4; ///< about the COM [kg m^2]
    double c_thigh = 0.1, c_shank = 0.1; ///< COM distance from the proximal joint [m]
    double foot_radius = 0.01;           ///< [m]; the foot bottom is l_shank from the knee
    double friction = 1.0;               ///< Coulomb coefficient, foot and ground [-]
    double restitution = 0.0;            ///< [-]
    double gravity = 9.81;               ///< [m/s^2]
    double scale = 10.0;                 ///< Box2D world units per metre [-]
    bool torso_locked = true;            ///< Boom holds the torso pitch (x, y free).
    /// Free torso: the boom's pitch spring-damper, -(k theta + d theta'), applied before every
    /// Box2D step (0, 0: none) [N m/rad], [N m s/rad].
    double boom_k = 0.0, boom_d = 0.0;
    double hip_lower = -2.0, hip_upper = 2.0;  ///< hip limits, robot q [rad]
    double knee_lower = 0.0, knee_upper = 2.6; ///< knee limits: no hyperextension [rad]
    bool use_motors = true;                    ///< true: joint motors; false: ApplyTorque pairs
    double motor_speed = 1000.0;               ///< motor speed target magnitude [rad/s]
    int velocity_iterations = 8, position_iterations = 3; ///< solver iterations [-]
    double dt = 0.001;                                    ///< [s]
    double lift = 0.0; ///< initial height of the foot bottoms above ground (tests) [m]
    int substeps = 1;  ///< Box2D steps of dt / substeps per step() [-]
    /// Penalty ground instead of Box2D's rigid contact: the feet do not collide with the
    /// ground; each substep applies F_n = max(0, k d + c d') (d the foot circle's penetration)
    /// and a viscous friction -ct v_t capped at mu F_n at the contact point.
    bool penalty = false;
    // Chosen without walking: k gives the 19.2 N robot on one foot a static sink of 0.96 mm
    // (the middle of 0.5-2 mm), c the geometric middle of docs/paper.md 1.9's 50-200 N s/m
    // (damping ratio 0.25 of the robot on one foot); ct the largest tangential coefficient
    // with a factor 2 margin to the explicit stability limit h ct / m_eff < 2 at 8 substeps
    // (h = 0.125 ms; m_eff = 0.0187 kg, the shank's effective mass at the foot about the knee).
    double contact_k = 2.0e4;  ///< [N/m]
    double contact_c = 100.0;  ///< [N s/m]
    double contact_ct = 150.0; ///< [N s/m]
    /// Ground polyline vertices (x, y) [m] from x = ground_begin() to ground_end(), x
    /// non-decreasing (two-sided edges between them); empty: the flat ground y = 0.
    /// Needs the rigid contact (the penalty ground is flat).
    std::vector<double> ground_x, ground_y;
};

/// The extent of the ground [m].
double ground_begin();
double ground_end();

/// Links in the order of link_mass and cpg_sim_body: torso, L thigh, L shank, R thigh, R shank.
constexpr int kLinks = 5;

/// One link's rigid-body state, SI: the body origin (the proximal joint; torso: the hip),
/// the body angle, and the velocity of its centre of mass (Box2D's own variables, so a
/// state read and set back is the same bit for bit).
struct LinkState
{
    double x, y;   ///< body origin [m]
    double angle;  ///< [rad]
    double vx, vy; ///< centre-of-mass velocity [m/s]
    double omega;  ///< [rad/s]
};

/// Joint order as cpg_joint: L hip, L knee, R hip, R knee. Leg order L, R.
class Biped
{
  public:
    /// Builds the world with the robot standing: both legs at (hip q, knee q),
    /// both feet touching the ground at x = 0, zero velocity. Box2D's joint reference
    /// angles are 0, so the joint readings at t = 0 are (hip q, knee q): the posture is
    /// the true one, and the knee stop stays at the straight knee whatever the posture.
    Biped(const BipedParams &p, double hip_q, double knee_q);
    Biped(const Biped &) = delete;
    Biped &operator=(const Biped &) = delete;

    /// Set the joint torques for the next step (robot convention) [N m].
    void set_torques(const std::array<double, 4> &tau);
    /// An impulse (jx, jy) [N s] on link i (kLinks order) at once, at its centre of mass
    /// (local == nullptr) or at the point local (x, y) of its body frame [m].
    void apply_impulse(int i, double jx, double jy, const double *local);
    /// A force (fx, fy) [N] on link i held during the next step() (every substep), at its
    /// centre of mass (local == nullptr) or at a point of its body frame [m].
    void apply_force(int i, double fx, double fy, const double *local);
    /// One step of dt: `substeps` Box2D steps (penalty and applied forces before each).
    void step();
    LinkState link_state(int i) const;
    /// Place every link (no check here: Walker::set_state validates) and bring the contact
    /// lists up to date with a Box2D step of zero length (collision only, no integration).
    void set_link_states(const std::array<LinkState, kLinks> &s);
    /// Body angle of link i [rad].
    double link_angle(int i) const;
    /// World position of the point local (x, y) of link i's body frame [m].
    std::array<double, 2> link_point(int i, double x, double y) const;
    /// Penetration of the foot circle into the ground (> 0 in contact) [m].
    double foot_penetration(int leg) const;
    /// Largest penalty normal force of either foot over the last step() [N].
    double peak_normal_force() const
    {
        return fn_peak_;
    }

    std::array<double, 4> joint_angles() const; ///< robot q [rad]
    std::array<double, 4> joint_speeds() const; ///< robot qd [rad/s]
    std::array<bool, 2> foot_contacts() const;  ///< raw, touching the ground
    /// True if a shape other than a foot touches the ground.
    bool non_foot_contact() const;
    double hip_x() const;              ///< [m]
    double hip_y() const;              ///< [m]
    double hip_vx() const;             ///< [m/s]
    double torso_angle() const;        ///< [rad]
    double foot_x(int leg) const;      ///< foot centre [m]
    double foot_y(int leg) const;      ///< foot centre [m]
    double knee_x(int leg) const;      ///< [m]
    double knee_y(int leg) const;      ///< [m]
    double shank_angle(int leg) const; ///< body angle [rad]
    double total_mass() const;         ///< [kg]
    double momentum_x() const;         ///< total horizontal momentum of the links [N s]
    /// Mass [kg], COM inertia [kg m^2] and COM distance from the body origin [m]
    /// of link i (0 torso, 1 L thigh, 2 L shank, 3 R thigh, 4 R shank), read
    /// back from Box2D.
    void link_mass(int i, double *m, double *I_com, double *c) const;
    /// Joint limits as Box2D holds them (robot q) [rad].
    void joint_limits(int j, double *lo, double *hi) const;
    const BipedParams &params() const
    {
        return p_;
    }
    b2World &world()
    {
        return *world_;
    }

  private:
    struct Force
    {
        b2Body *body;
        b2Vec2 f, point; ///< world units
        bool centre;
    };
    b2Body *link(int i) const;
    b2Body *make_link(b2Vec2 origin_m, double half_w, double len, bool foot, b2Fixture **foot_fx);
    void set_mass(b2Body *b, double m, double I_com, double c);

    BipedParams p_;
    std::unique_ptr<b2World> world_;
    b2Body *ground_ = nullptr;
    b2Body *torso_ = nullptr;
    std::array<b2Body *, 2> thigh_{}, shank_{};
    std::array<b2Fixture *, 2> foot_{};
    std::array<b2RevoluteJoint *, 4> joint_{};
    std::array<double, 4> tau_{};
    double fn_peak_ = 0.0;
    std::vector<Force> forces_; ///< applied during the next step()
    void apply_ground_forces();
    void apply_forces();
    void apply_boom();
};

} // namespace cpgsim
