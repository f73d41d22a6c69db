// SPDX-License-Identifier: Apache-2.0
#include "biped.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cpgsim
{

namespace
{
constexpr int kLegs = 2;
// Robot shapes share a negative group index: they never collide with each other.
constexpr int16 kRobotGroup = -1;
// Collision boxes (not in Table I; the masses are set separately) [m].
constexpr double kTorsoHalfWidth = 0.02, kTorsoHalfHeight = 0.005;
constexpr double kThighHalfWidth = 0.006, kShankHalfWidth = 0.004;
// Ground from -20 m to +500 m. Above 100 world units per metre a float's resolution at the
// far end (500 m * 100 * 1.2e-7 = 6 mm of units) exceeds Box2D's linear slop, and far above
// it the inertias overflow (Box2D aborts on a non-positive inertia).
constexpr double kGroundBegin = -20.0, kGroundEnd = 500.0, kMaxScale = 100.0;

b2Vec2 down(double angle, double len)
{
    return b2Vec2(static_cast<float>(len * std::sin(angle)),
                  static_cast<float>(-len * std::cos(angle)));
}
} // namespace

double ground_begin()
{
    return kGroundBegin;
}
double ground_end()
{
    return kGroundEnd;
}

Biped::Biped(const BipedParams &p, double hip_q, double knee_q) : p_(p)
{
    if (!(p.scale > 0.0 && p.scale <= kMaxScale))
        throw std::invalid_argument("biped: scale must be in (0, 100] units/m");
    if (!(p.dt > 0.0 && std::isfinite(p.dt)))
        throw std::invalid_argument("biped: dt must be finite and > 0 s");
    if (!(p.foot_radius > 0.0 && p.foot_radius < 0.5 * p.l_shank))
        throw std::invalid_argument("biped: foot_radius must be in (0, l_shank / 2) m");
    // more than 1000 solver iterations per step is a typo, not a setting (it would run for hours)
    if (p.substeps < 1 || p.substeps > 1000)
        throw std::invalid_argument("biped: substeps must be 1..1000");
    if (!(p.contact_k > 0.0 && std::isfinite(p.contact_k) && p.contact_c >= 0.0 &&
          std::isfinite(p.contact_c) && p.contact_ct >= 0.0 && std::isfinite(p.contact_ct)))
        throw std::invalid_argument(
            "biped: penalty contact needs contact_k > 0 N/m, contact_c >= 0 and contact_ct >= 0 "
            "N s/m, all finite");
    if (!(p.m_torso > 0.0 && std::isfinite(p.m_torso)))
        throw std::invalid_argument("biped: torso_mass must be finite and > 0 kg");
    // Box2D aborts on a degenerate inertia: Table I's x 1/40 .. x 2300
    if (!(p.I_torso >= 1e-5 && p.I_torso <= 1.0))
        throw std::invalid_argument("biped: torso_inertia must be in [1e-5, 1] kg m^2");
    if (!(p.boom_k >= 0.0 && p.boom_k <= 1e4 && p.boom_d >= 0.0 && p.boom_d <= 10.0))
        throw std::invalid_argument("biped: boom_stiffness must be in [0, 1e4] N m/rad and "
                                    "boom_damping in [0, 10] N m s/rad");
    if (!(p.c_thigh >= 0.0 && p.c_thigh <= p.l_thigh))
        throw std::invalid_argument("biped: thigh_com must be in [0, l_thigh] m");
    if (!p.ground_x.empty() &&
        (p.penalty || p.ground_x.size() != p.ground_y.size() || p.ground_x.size() < 2))
        throw std::invalid_argument("biped: a slope, step or rough ground needs the rigid "
                                    "contact (--contact rigid): the penalty ground is flat");
    if (!(p.friction >= 0.0 && std::isfinite(p.friction)))
        throw std::invalid_argument("biped: friction must be finite and >= 0");
    if (!(hip_q >= p.hip_lower && hip_q <= p.hip_upper && knee_q >= p.knee_lower &&
          knee_q <= p.knee_upper))
        throw std::invalid_argument("biped: the standing posture (init_hip, init_knee) must be "
                                    "within the joint limits");
    if (p.velocity_iterations < 1 || p.velocity_iterations > 1000 || p.position_iterations < 0 ||
        p.position_iterations > 1000)
        throw std::invalid_argument("biped: iterations must be velocity 1..1000, position 0..1000");
    // Box2D needs every shape at least its linear slop thick in world units: thinner boxes
    // abort in its mass computation (area assertion) or collide wrongly.
    const double thinnest = std::min({2.0 * kShankHalfWidth, 2.0 * kTorsoHalfHeight,
                                      2.0 * p.foot_radius, p.l_shank - 2.0 * p.foot_radius});
    if (!(thinnest * p.scale >= static_cast<double>(b2_linearSlop)))
        throw std::invalid_argument("biped: scale * thinnest shape (" + std::to_string(thinnest) +
                                    " m) must be >= Box2D's linear slop (" +
                                    std::to_string(b2_linearSlop) + " units)");
    const double S = p.scale;
    world_ = std::make_unique<b2World>(b2Vec2(0.0f, static_cast<float>(-p.gravity * S)));
    world_->SetAllowSleeping(false);
    // no continuous collision: at 1 ms steps a foot moves < 5 mm, half its radius, so it
    // cannot tunnel; the time-of-impact pass would cost ~15 % of the step for nothing
    world_->SetContinuousPhysics(false);

    b2BodyDef gd;
    ground_ = world_->CreateBody(&gd);
    b2EdgeShape edge;
    b2FixtureDef gfd;
    gfd.shape = &edge;
    gfd.friction = static_cast<float>(p.friction);
    gfd.restitution = static_cast<float>(p.restitution);
    if (p.ground_x.empty())
    {
        edge.SetTwoSided(b2Vec2(static_cast<float>(kGroundBegin * S), 0.0f),
                         b2Vec2(static_cast<float>(kGroundEnd * S), 0.0f));
        ground_->CreateFixture(&gfd);
    }
    for (size_t i = 1; i < p.ground_x.size(); ++i)
    {
        // two-sided edges: a step's vertical face stops a foot from either side
        const b2Vec2 a(static_cast<float>(p.ground_x[i - 1] * S),
                       static_cast<float>(p.ground_y[i - 1] * S));
        const b2Vec2 b(static_cast<float>(p.ground_x[i] * S),
                       static_cast<float>(p.ground_y[i] * S));
        if (b2DistanceSquared(a, b) <= b2_linearSlop * b2_linearSlop)
            continue;
        edge.SetTwoSided(a, b);
        ground_->CreateFixture(&gfd);
    }

    // Standing posture: both legs alike, torso level, foot bottoms on y = 0 at x = 0.
    const double th = -hip_q;                    // thigh body angle
    const double sh = th - knee_q;               // shank body angle
    const double lf = p.l_shank - p.foot_radius; // knee to foot centre
    const b2Vec2 foot_rel = down(th, p.l_thigh) + down(sh, lf);
    const b2Vec2 hip(-foot_rel.x, -foot_rel.y + static_cast<float>(p.foot_radius + p.lift));
    const b2Vec2 knee = hip + down(th, p.l_thigh);

    torso_ = make_link(hip, kTorsoHalfWidth, 0.0, false, nullptr);
    for (int leg = 0; leg < kLegs; ++leg)
    {
        thigh_[leg] = make_link(hip, kThighHalfWidth, p.l_thigh, false, nullptr);
        thigh_[leg]->SetTransform(thigh_[leg]->GetPosition(), static_cast<float>(th));
        shank_[leg] = make_link(knee, kShankHalfWidth, p.l_shank, true, &foot_[leg]);
        shank_[leg]->SetTransform(shank_[leg]->GetPosition(), static_cast<float>(sh));
    }

    // Joints: bodyA/bodyB chosen so that the Box2D angle (angleB - angleA) is the robot q.
    const float dtorq = 0.0f;
    for (int leg = 0; leg < kLegs; ++leg)
    {
        b2RevoluteJointDef hj;
        hj.Initialize(thigh_[leg], torso_,
                      b2Vec2(hip.x * static_cast<float>(S), hip.y * static_cast<float>(S)));
        // Initialize took the posture as the reference: the readings would start at 0
        hj.referenceAngle = 0.0f;
        hj.enableLimit = true;
        hj.lowerAngle = static_cast<float>(p.hip_lower);
        hj.upperAngle = static_cast<float>(p.hip_upper);
        hj.enableMotor = p.use_motors;
        hj.maxMotorTorque = dtorq;
        joint_[2 * leg] = static_cast<b2RevoluteJoint *>(world_->CreateJoint(&hj));
        b2RevoluteJointDef kj;
        kj.Initialize(shank_[leg], thigh_[leg],
                      b2Vec2(knee.x * static_cast<float>(S), knee.y * static_cast<float>(S)));
        kj.referenceAngle = 0.0f;
        kj.enableLimit = true;
        kj.lowerAngle = static_cast<float>(p.knee_lower);
        kj.upperAngle = static_cast<float>(p.knee_upper);
        kj.enableMotor = p.use_motors;
        kj.maxMotorTorque = dtorq;
        joint_[2 * leg + 1] = static_cast<b2RevoluteJoint *>(world_->CreateJoint(&kj));
    }

    // Mass data last: SetFixedRotation and CreateFixture reset it (Box2D 2.4).
    torso_->SetFixedRotation(p.torso_locked);
    set_mass(torso_, p.m_torso, p.I_torso, 0.0);
    for (int leg = 0; leg < kLegs; ++leg)
    {
        set_mass(thigh_[leg], p.m_thigh, p.I_thigh, p.c_thigh);
        set_mass(shank_[leg], p.m_shank, p.I_shank, p.c_shank);
    }
}

b2Body *Biped::make_link(b2Vec2 origin_m, double half_w, double len, bool foot, b2Fixture **foot_fx)
{
    const double S = p_.scale;
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(origin_m.x * static_cast<float>(S), origin_m.y * static_cast<float>(S));
    b2Body *b = world_->CreateBody(&bd);
    b2FixtureDef fd;
    fd.density = 1.0f; // overwritten by set_mass; a density of 0 would mean mass 0
    fd.friction = static_cast<float>(p_.friction);
    fd.restitution = static_cast<float>(p_.restitution);
    fd.filter.groupIndex = kRobotGroup;
    b2PolygonShape box;
    if (len <= 0.0)
    {
        // torso: a small plate centred on the hip
        box.SetAsBox(static_cast<float>(half_w * S), static_cast<float>(kTorsoHalfHeight * S));
    }
    else
    {
        // link body: from the joint to two foot radii above the link end, so
        // that only the foot circle reaches the ground in normal walking
        const double shaft = foot ? len - 2.0 * p_.foot_radius : len;
        box.SetAsBox(static_cast<float>(half_w * S), static_cast<float>(0.5 * shaft * S),
                     b2Vec2(0.0f, static_cast<float>(-0.5 * shaft * S)), 0.0f);
    }
    fd.shape = &box;
    b->CreateFixture(&fd);
    if (foot)
    {
        b2CircleShape c;
        c.m_radius = static_cast<float>(p_.foot_radius * S);
        c.m_p.Set(0.0f, static_cast<float>(-(len - p_.foot_radius) * S));
        fd.shape = &c;
        // penalty ground: the foot collides with nothing in Box2D (apply_ground_forces)
        if (p_.penalty)
            fd.filter.maskBits = 0;
        *foot_fx = b->CreateFixture(&fd);
    }
    return b;
}

void Biped::set_mass(b2Body *b, double m, double I_com, double c)
{
    const double S = p_.scale;
    b2MassData md;
    md.mass = static_cast<float>(m);
    md.center.Set(0.0f, static_cast<float>(-c * S));
    // Box2D wants the inertia about the body origin
    md.I = static_cast<float>((I_com + m * c * c) * S * S);
    b->SetMassData(&md);
}

void Biped::set_torques(const std::array<double, 4> &tau)
{
    tau_ = tau;
}

b2Body *Biped::link(int i) const
{
    return i == 0 ? torso_
                  : (i == 1 ? thigh_[0] : (i == 2 ? shank_[0] : (i == 3 ? thigh_[1] : shank_[1])));
}

void Biped::apply_impulse(int i, double jx, double jy, const double *local)
{
    // world units: the momentum's length scales by `scale`, the mass does not
    const double S = p_.scale;
    b2Body *b = link(i);
    const b2Vec2 j(static_cast<float>(jx * S), static_cast<float>(jy * S));
    if (local == nullptr)
        b->ApplyLinearImpulseToCenter(j, true);
    else
        b->ApplyLinearImpulse(j,
                              b->GetWorldPoint(b2Vec2(static_cast<float>(local[0] * S),
                                                      static_cast<float>(local[1] * S))),
                              true);
}

void Biped::apply_force(int i, double fx, double fy, const double *local)
{
    const double S = p_.scale;
    Force f;
    f.body = link(i);
    f.f.Set(static_cast<float>(fx * S), static_cast<float>(fy * S));
    f.centre = local == nullptr;
    f.point = f.centre ? b2Vec2(0.0f, 0.0f)
                       : b2Vec2(static_cast<float>(local[0] * S), static_cast<float>(local[1] * S));
    forces_.push_back(f);
}

// Box2D clears the forces after every Step: the held ones go in before each substep, at the
// body point where the body is then.
void Biped::apply_forces()
{
    for (const Force &f : forces_)
    {
        if (f.centre)
            f.body->ApplyForceToCenter(f.f, true);
        else
            f.body->ApplyForce(f.f, f.body->GetWorldPoint(f.point), true);
    }
}

// Box2D clears applied torques after every Step: the boom's goes in before each one, from the
// torso's state then.
void Biped::apply_boom()
{
    if (p_.torso_locked || (p_.boom_k == 0.0 && p_.boom_d == 0.0))
        return;
    const double t = -(p_.boom_k * torso_->GetAngle() + p_.boom_d * torso_->GetAngularVelocity());
    torso_->ApplyTorque(static_cast<float>(t * p_.scale * p_.scale), true);
}

void Biped::step()
{
    const double S2 = p_.scale * p_.scale;
    for (int j = 0; j < 4; ++j)
    {
        b2RevoluteJoint *jt = joint_[j];
        const double t = tau_[j] * S2;
        if (p_.use_motors)
        {
            // the solver applies exactly |tau| toward the (unreachable) speed target
            jt->SetMaxMotorTorque(static_cast<float>(std::fabs(t)));
            jt->SetMotorSpeed(
                static_cast<float>(t > 0.0 ? p_.motor_speed : (t < 0.0 ? -p_.motor_speed : 0.0)));
        }
        else
        {
            // equal and opposite: +tau on bodyB (angle B - A grows), -tau on bodyA
            jt->GetBodyB()->ApplyTorque(static_cast<float>(t), true);
            jt->GetBodyA()->ApplyTorque(static_cast<float>(-t), true);
        }
    }
    if (p_.substeps == 1 && !p_.penalty)
    {
        apply_forces();
        apply_boom();
        world_->Step(static_cast<float>(p_.dt), p_.velocity_iterations, p_.position_iterations);
        forces_.clear();
        return;
    }
    fn_peak_ = 0.0;
    const float h = static_cast<float>(p_.dt / p_.substeps);
    for (int k = 0; k < p_.substeps; ++k)
    {
        if (k > 0 && !p_.use_motors)
            for (int j = 0; j < 4; ++j)
            {
                // Box2D clears applied torques after each Step: apply them for every substep
                b2RevoluteJoint *jt = joint_[j];
                const double t = tau_[j] * S2;
                jt->GetBodyB()->ApplyTorque(static_cast<float>(t), true);
                jt->GetBodyA()->ApplyTorque(static_cast<float>(-t), true);
            }
        if (p_.penalty)
            apply_ground_forces();
        apply_forces();
        apply_boom();
        world_->Step(h, p_.velocity_iterations, p_.position_iterations);
    }
    forces_.clear();
}

LinkState Biped::link_state(int i) const
{
    const b2Body *b = link(i);
    const double S = p_.scale;
    const b2Vec2 x = b->GetPosition(), v = b->GetLinearVelocity();
    return LinkState{x.x / S, x.y / S, b->GetAngle(), v.x / S, v.y / S, b->GetAngularVelocity()};
}

void Biped::set_link_states(const std::array<LinkState, kLinks> &s)
{
    const double S = p_.scale;
    for (int i = 0; i < kLinks; ++i)
    {
        b2Body *b = link(i);
        const LinkState &l = s[static_cast<size_t>(i)];
        b->SetTransform(b2Vec2(static_cast<float>(l.x * S), static_cast<float>(l.y * S)),
                        static_cast<float>(l.angle));
        b->SetLinearVelocity(b2Vec2(static_cast<float>(l.vx * S), static_cast<float>(l.vy * S)));
        b->SetAngularVelocity(static_cast<float>(l.omega));
    }
    // a zero step runs the collision pass only (b2World::Step solves only for dt > 0), so
    // the contacts read at once are those of the new posture
    world_->Step(0.0f, p_.velocity_iterations, p_.position_iterations);
}

double Biped::link_angle(int i) const
{
    return link(i)->GetAngle();
}

std::array<double, 2> Biped::link_point(int i, double x, double y) const
{
    const double S = p_.scale;
    const b2Vec2 w =
        link(i)->GetWorldPoint(b2Vec2(static_cast<float>(x * S), static_cast<float>(y * S)));
    return {w.x / S, w.y / S};
}

double Biped::foot_penetration(int leg) const
{
    return p_.foot_radius - foot_y(leg); // the ground is y = 0
}

void Biped::apply_ground_forces()
{
    const double S = p_.scale;
    const double lf = (p_.l_shank - p_.foot_radius) * S;
    for (int leg = 0; leg < kLegs; ++leg)
    {
        const double d = foot_penetration(leg);
        if (!(d > 0.0))
            continue;
        b2Body *b = shank_[leg];
        const b2Vec2 centre = b->GetWorldPoint(b2Vec2(0.0f, static_cast<float>(-lf)));
        // contact point: the lowest point of the circle (a rolling foot has v_t = 0 there)
        const b2Vec2 cp(centre.x, centre.y - static_cast<float>(p_.foot_radius * S));
        const b2Vec2 v = b->GetLinearVelocityFromWorldPoint(cp);
        const double vx = v.x / S, vy = v.y / S; // [m/s]
        const double fn = std::max(0.0, p_.contact_k * d - p_.contact_c * vy);
        const double cap = p_.friction * fn;
        const double ft = std::max(-cap, std::min(cap, -p_.contact_ct * vx));
        fn_peak_ = std::max(fn_peak_, fn);
        // forces in world units: lengths scale by S, masses do not
        b->ApplyForce(b2Vec2(static_cast<float>(ft * S), static_cast<float>(fn * S)), cp, true);
    }
}

std::array<double, 4> Biped::joint_angles() const
{
    std::array<double, 4> q{};
    for (int j = 0; j < 4; ++j)
        q[j] = joint_[j]->GetJointAngle();
    return q;
}

std::array<double, 4> Biped::joint_speeds() const
{
    std::array<double, 4> qd{};
    for (int j = 0; j < 4; ++j)
        qd[j] = joint_[j]->GetJointSpeed();
    return qd;
}

std::array<bool, 2> Biped::foot_contacts() const
{
    std::array<bool, 2> c{false, false};
    if (p_.penalty)
    {
        for (int leg = 0; leg < kLegs; ++leg)
            c[leg] = foot_penetration(leg) > 0.0;
        return c;
    }
    for (int leg = 0; leg < kLegs; ++leg)
        for (const b2ContactEdge *e = shank_[leg]->GetContactList(); e; e = e->next)
        {
            const b2Contact *k = e->contact;
            if (k->IsTouching() &&
                (k->GetFixtureA() == foot_[leg] || k->GetFixtureB() == foot_[leg]))
                c[leg] = true;
        }
    return c;
}

bool Biped::non_foot_contact() const
{
    for (const b2ContactEdge *e = ground_->GetContactList(); e; e = e->next)
    {
        const b2Contact *k = e->contact;
        if (!k->IsTouching())
            continue;
        const b2Fixture *f =
            k->GetFixtureA()->GetBody() == ground_ ? k->GetFixtureB() : k->GetFixtureA();
        if (f != foot_[0] && f != foot_[1])
            return true;
    }
    return false;
}

double Biped::hip_x() const
{
    return torso_->GetPosition().x / p_.scale;
}
double Biped::hip_y() const
{
    return torso_->GetPosition().y / p_.scale;
}
double Biped::hip_vx() const
{
    return torso_->GetLinearVelocity().x / p_.scale;
}
double Biped::torso_angle() const
{
    return torso_->GetAngle();
}

double Biped::foot_x(int leg) const
{
    const double lf = (p_.l_shank - p_.foot_radius) * p_.scale;
    return shank_[leg]->GetWorldPoint(b2Vec2(0.0f, static_cast<float>(-lf))).x / p_.scale;
}

double Biped::foot_y(int leg) const
{
    const double lf = (p_.l_shank - p_.foot_radius) * p_.scale;
    return shank_[leg]->GetWorldPoint(b2Vec2(0.0f, static_cast<float>(-lf))).y / p_.scale;
}

double Biped::knee_x(int leg) const
{
    return shank_[leg]->GetPosition().x / p_.scale;
}
double Biped::knee_y(int leg) const
{
    return shank_[leg]->GetPosition().y / p_.scale;
}
double Biped::shank_angle(int leg) const
{
    return shank_[leg]->GetAngle();
}

double Biped::total_mass() const
{
    double m = torso_->GetMass();
    for (int leg = 0; leg < kLegs; ++leg)
        m += thigh_[leg]->GetMass() + shank_[leg]->GetMass();
    return m;
}

double Biped::momentum_x() const
{
    double p = torso_->GetMass() * torso_->GetLinearVelocity().x;
    for (int leg = 0; leg < kLegs; ++leg)
        p += thigh_[leg]->GetMass() * thigh_[leg]->GetLinearVelocity().x +
             shank_[leg]->GetMass() * shank_[leg]->GetLinearVelocity().x;
    return p / p_.scale;
}

void Biped::link_mass(int i, double *m, double *I_com, double *c) const
{
    const b2Body *b = link(i);
    const double S = p_.scale;
    const b2Vec2 lc = b->GetLocalCenter();
    *m = b->GetMass();
    *c = std::sqrt(static_cast<double>(lc.x) * lc.x + static_cast<double>(lc.y) * lc.y) / S;
    // GetInertia is about the body origin; for a locked torso Box2D reports 0
    *I_com = b->GetInertia() / (S * S) - *m * (*c) * (*c);
}

void Biped::joint_limits(int j, double *lo, double *hi) const
{
    *lo = joint_[j]->GetLowerLimit();
    *hi = joint_[j]->GetUpperLimit();
}

} // namespace cpgsim
