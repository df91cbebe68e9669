// Debug-draw data (kj_mechanism_debug_draw): what it draws sits where the joints are (their world
// anchors, from the readouts and the bodies' poses), the open class marks exactly the joints that
// miss, limits and targets are drawn where they are, and bad calls write nothing.
#include "editor_support.hpp"
#include "motion_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace kjtest;

namespace {

struct Drawing {
    std::vector<kj_draw_segment> segments;
    std::vector<kj_draw_point> points;
    std::vector<kj_draw_label> labels;
};

Drawing draw(kj_mechanism_id m, int32_t flags = 0, double symbol_mm = 0.0) {
    int32_t s = 0, p = 0, l = 0;
    EXPECT_EQ(kj_mechanism_debug_draw(m, flags, symbol_mm, nullptr, 0, &s, nullptr, 0, &p, nullptr, 0, &l), KJ_OK)
        << kj_last_error_message();
    Drawing d;
    d.segments.resize(static_cast<size_t>(s));
    d.points.resize(static_cast<size_t>(p));
    d.labels.resize(static_cast<size_t>(l));
    EXPECT_EQ(kj_mechanism_debug_draw(m, flags, symbol_mm, d.segments.data(), s, &s, d.points.data(), p, &p, d.labels.data(), l, &l), KJ_OK)
        << kj_last_error_message();
    EXPECT_EQ(static_cast<size_t>(s), d.segments.size());
    return d;
}

double apart(const kj_vec3& a, const kj_vec3& b) { return (to_eigen(a) - to_eigen(b)).norm(); }

// Every drawn anchor, connector and gap at the joints' world anchors (the bodies' origins at the
// connectors' other end); the open style and the gaps on exactly the joints the readouts call open,
// which are those whose position rows miss by more than `tolerance` (or whose orientation rows miss).
void expect_drawn_where_the_joints_are(kj_mechanism_id m, double tolerance, const char* what) {
    const Drawing d = draw(m);
    const std::vector<kj_joint_readout> joints = readouts(m);
    std::vector<int> gaps(joints.size(), 0);
    for (const kj_joint_readout& r : joints) {
        if (r.residual_mm > tolerance) {
            EXPECT_EQ(r.open, 1) << what;
        }
        if (r.open) {
            EXPECT_TRUE(r.residual_mm > tolerance || r.residual_deg > 0.0) << what;
        }
    }
    for (const kj_draw_point& p : d.points) {
        ASSERT_GE(p.joint, 0);
        const kj_joint_readout& r = joints[static_cast<size_t>(p.joint)];
        EXPECT_EQ(p.kind, KJ_DRAW_ANCHOR);
        const kj_vec3& anchor = (p.style & KJ_STYLE_BODY_A) ? r.anchor_a : r.anchor_b;
        EXPECT_EQ(std::memcmp(&p.at, &anchor, sizeof anchor), 0) << what << " joint " << p.joint;
        EXPECT_EQ((p.style & KJ_STYLE_OPEN) != 0, r.open == 1) << what << " joint " << p.joint;
    }
    for (const kj_draw_segment& s : d.segments) {
        if (s.joint < 0) continue;
        const kj_joint_readout& r = joints[static_cast<size_t>(s.joint)];
        EXPECT_EQ((s.style & KJ_STYLE_OPEN) != 0, r.open == 1) << what << " joint " << s.joint;
        if (s.kind == KJ_DRAW_CONNECTOR) {
            const bool side_a = (s.style & KJ_STYLE_BODY_A) != 0;
            EXPECT_EQ(s.body, side_a ? definition(m, s.joint).body_a : definition(m, s.joint).body_b);
            kj_pose pose{};
            ASSERT_EQ(kj_body_get_pose(m, s.body, &pose), KJ_OK);
            EXPECT_EQ(std::memcmp(&s.from, &pose.position, sizeof pose.position), 0);
            EXPECT_EQ(std::memcmp(&s.to, side_a ? &r.anchor_a : &r.anchor_b, sizeof s.to), 0);
        }
        if (s.kind == KJ_DRAW_GAP) {
            ++gaps[static_cast<size_t>(s.joint)];
            EXPECT_EQ(std::memcmp(&s.from, &r.anchor_a, sizeof s.from), 0);
            EXPECT_EQ(std::memcmp(&s.to, &r.anchor_b, sizeof s.to), 0);
        }
        // A turning joint's axis is centred on its anchor.
        if (s.kind == KJ_DRAW_AXIS && (r.type == KJ_JOINT_REVOLUTE || r.type == KJ_JOINT_SCREW)) {
            const Vec3 middle = 0.5 * (to_eigen(s.from) + to_eigen(s.to));
            EXPECT_LT((middle - to_eigen(r.anchor_a)).norm(), 1e-9) << what << " joint " << s.joint;
        }
    }
    for (size_t j = 0; j < joints.size(); ++j) {
        if (joints[j].type != KJ_JOINT_DISTANCE) {
            EXPECT_EQ(gaps[j], joints[j].open ? 1 : 0) << what << " joint " << j;
        }
    }
}

}  // namespace

TEST(DebugDraw, Delta19IsDrawnWhereItsJointsAreAndNothingIsOpen) {
    MechanismHandle m;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    ASSERT_TRUE(solve(m).converged);
    expect_drawn_where_the_joints_are(m, 1e-10, "delta19");
    const Drawing drawing = draw(m);
    EXPECT_EQ(drawing.points.size(), 2 * readouts(m).size());
    for (const kj_draw_segment& s : drawing.segments) EXPECT_EQ(s.style & KJ_STYLE_OPEN, 0);
    // Without connectors and labels: the connectors and labels alone are gone.
    const Drawing bare = draw(m, KJ_DRAW_NO_CONNECTORS | KJ_DRAW_NO_LABELS);
    size_t connectors = 0;
    for (const kj_draw_segment& s : drawing.segments) connectors += s.kind == KJ_DRAW_CONNECTOR ? 1 : 0;
    EXPECT_GT(connectors, 0u);
    EXPECT_EQ(bare.segments.size(), drawing.segments.size() - connectors);
    EXPECT_TRUE(bare.labels.empty());
    EXPECT_FALSE(drawing.labels.empty());
}

// A body moved off its closed pose: the open class and the gaps are on exactly its joints.
TEST(DebugDraw, TheOpenClassIsExactlyOnTheJointsAPoseLeavesOpen) {
    MechanismHandle m;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    ASSERT_TRUE(solve(m).converged);
    move_body_by(m, d.platform, Vec3(0.0, 0.0, 2.0));
    expect_drawn_where_the_joints_are(m, 1e-10, "delta19, platform moved");
    int open = 0;
    for (const kj_draw_segment& s : draw(m).segments) {
        if (s.kind != KJ_DRAW_GAP) continue;
        const kj_joint_def def = definition(m, s.joint);
        EXPECT_TRUE(def.body_a == d.platform || def.body_b == d.platform) << "joint " << s.joint;
        ++open;
    }
    EXPECT_GE(open, 4);
}

// A gripper whose plunger is pinned 200 mm beyond its links' reach: the solve fails and leaves the
// plunger's two link joints open by the 200 mm; they, and only they, are drawn open.
TEST(DebugDraw, AGripperASolveLeavesOpenIsDrawnOpenThere) {
    MechanismHandle m;
    kjref_gripper g{};
    KJ_ASSERT_OK(kjref_build_gripper(m, &g));
    ASSERT_TRUE(solve(m).converged);
    pin_plunger_beyond_reach(m, g, 200.0);
    const kj_solve_report report = solve(m);
    ASSERT_FALSE(report.converged);
    expect_drawn_where_the_joints_are(m, 1e-10, "gripper");
    std::vector<int32_t> open;
    for (const kj_draw_segment& s : draw(m).segments) {
        if (s.kind == KJ_DRAW_GAP) open.push_back(s.joint);
    }
    ASSERT_EQ(open.size(), 2u);
    for (int32_t joint : open) {
        const kj_joint_def def = definition(m, joint);
        EXPECT_TRUE(def.body_a == g.plunger || def.body_b == g.plunger) << "joint " << joint;
        EXPECT_NEAR(readouts(m)[static_cast<size_t>(joint)].residual_mm, 200.0, 1e-9);
    }
    // The solve's own evaluation agrees: its structural position residual is the largest joint's.
    double largest = 0.0;
    for (const kj_joint_readout& r : readouts(m)) largest = std::max(largest, r.residual_mm);
    EXPECT_EQ(report.structural_position_mm, largest);
}

// A revolute limit's arc: its ends where the needle would stand at each limit, 0.6 symbol sizes out;
// near the limit the joint is drawn so.
TEST(DebugDraw, ARockersLimitArcAndNearness) {
    MechanismHandle m;
    kjref_fourbar fb{};
    ASSERT_TRUE(hold_rocker_at_its_limit(m, fb));
    const double size = 10.0;
    const Drawing d = draw(m, 0, size);
    const kj_joint_readout r = readouts(m)[static_cast<size_t>(fb.rocker_ground)];
    int arc = 0;
    for (const kj_draw_segment& s : d.segments) {
        if (s.joint != fb.rocker_ground) continue;
        EXPECT_NE(s.style & KJ_STYLE_NEAR_LIMIT, 0);
        if (s.kind != KJ_DRAW_LIMIT) continue;
        ++arc;
        // The arc's pieces lie on the 0.6-size circle about the anchor (its two spokes start at it).
        const double from = apart(s.from, r.anchor_a), to = apart(s.to, r.anchor_a);
        EXPECT_TRUE(std::abs(from - 0.6 * size) < 1e-9 || from < 1e-9) << from;
        EXPECT_NEAR(to, 0.6 * size, 1e-9);
    }
    // 52 degrees of limits: the arc in 24ths of a turn, at least two pieces, and its two spokes.
    EXPECT_EQ(arc, 2 + static_cast<int>(std::ceil(24 * (r.upper_limit[0] - r.lower_limit[0]) / 360.0)));
    // The label says the rocker's value.
    bool labelled = false;
    for (const kj_draw_label& l : d.labels) {
        if (l.joint != fb.rocker_ground) continue;
        labelled = true;
        EXPECT_NEAR(std::strtod(l.text, nullptr), r.scalar_value[0], 0.005) << l.text;
        EXPECT_NE(std::strstr(l.text, "deg"), nullptr) << l.text;
    }
    EXPECT_TRUE(labelled);
}

// A target's crosshair is centred on it, its line runs from the link's point to it, and it is
// drawn unreachable exactly when the link misses it.
TEST(DebugDraw, TargetsAreDrawnReachableOrNot) {
    MechanismHandle m;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    ASSERT_TRUE(solve(m).converged);
    for (double z : {d.platform_z - 20.0, -5000.0}) {
        const kj_vec3 aim{10.0, -5.0, z};
        KJ_ASSERT_OK(kj_mechanism_set_target(m, d.platform, kj_vec3{0, 0, 0}, aim));
        const kj_solve_report report = solve(m);
        const BodyPose platform = pose_of(m, d.platform);
        int crosshair = 0, lines = 0;
        for (const kj_draw_segment& s : draw(m).segments) {
            if (s.kind != KJ_DRAW_TARGET && s.kind != KJ_DRAW_TARGET_LINE) continue;
            EXPECT_EQ((s.style & KJ_STYLE_UNREACHABLE) != 0, report.reachable == 0) << "z " << z;
            EXPECT_EQ(s.body, d.platform);
            if (s.kind == KJ_DRAW_TARGET) {
                ++crosshair;
                EXPECT_LT(apart(kj_vec3{0.5 * (s.from.x + s.to.x), 0.5 * (s.from.y + s.to.y), 0.5 * (s.from.z + s.to.z)}, aim), 1e-9);
            } else {
                ++lines;
                EXPECT_LT((to_eigen(s.from) - platform.position).norm(), 1e-9);
                EXPECT_EQ(std::memcmp(&s.to, &aim, sizeof aim), 0);
            }
        }
        EXPECT_EQ(crosshair, 3);
        EXPECT_EQ(lines, 1);
    }
}

TEST(DebugDraw, BadCallsAreRefusedAndWriteNothing) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    int32_t s = 0, p = 0, l = 0;
    EXPECT_EQ(kj_mechanism_debug_draw(m, 0, 0.0, nullptr, 0, nullptr, nullptr, 0, &p, nullptr, 0, &l), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_debug_draw(m, 0, -1.0, nullptr, 0, &s, nullptr, 0, &p, nullptr, 0, &l), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_debug_draw(m, 0, NAN, nullptr, 0, &s, nullptr, 0, &p, nullptr, 0, &l), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_debug_draw(m, 64, 0.0, nullptr, 0, &s, nullptr, 0, &p, nullptr, 0, &l), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_debug_draw(KJ_NULL_MECHANISM, 0, 0.0, nullptr, 0, &s, nullptr, 0, &p, nullptr, 0, &l), KJ_ERROR_INVALID_HANDLE);
    KJ_ASSERT_OK(kj_mechanism_debug_draw(m, 0, 0.0, nullptr, 0, &s, nullptr, 0, &p, nullptr, 0, &l));
    ASSERT_GT(s, 1);
    std::vector<kj_draw_segment> segments(static_cast<size_t>(s));
    std::vector<kj_draw_point> points(static_cast<size_t>(p));
    std::memset(segments.data(), 0xAB, segments.size() * sizeof segments[0]);
    std::memset(points.data(), 0xAB, points.size() * sizeof points[0]);
    // The segments are one short: nothing is written, not even the points that would fit.
    EXPECT_EQ(kj_mechanism_debug_draw(m, 0, 0.0, segments.data(), s - 1, &s, points.data(), p, &p, nullptr, 0, &l), KJ_ERROR_CAPACITY);
    EXPECT_EQ(static_cast<size_t>(s), segments.size());
    for (const unsigned char* b = reinterpret_cast<const unsigned char*>(points.data());
         b < reinterpret_cast<const unsigned char*>(points.data() + points.size()); ++b)
        ASSERT_EQ(*b, 0xAB);
}
