// The slider crank the core tests share: crank 50 about z at the origin, assembled at 90 deg; rod
// 150 from the crank pin to the slider, which slides on the x axis.
#pragma once

#include "model/mechanism.hpp"
#include "solve/workspaces.hpp"

#include <cmath>

namespace kj {

struct SliderCrank {
    Mechanism m;
    Workspaces workspaces;
    int crank_pivot = -1;
    int crank = -1;

    SliderCrank() {
        const double x = std::sqrt(150.0 * 150.0 - 50.0 * 50.0);
        crank = m.add_body("crank", Pose{}, false);
        const int rod = m.add_body("rod", Pose{Vec3(0, 50, 0), Quat::Identity()}, false);
        const int slider = m.add_body("slider", Pose{Vec3(x, 0, 0), Quat::Identity()}, false);
        JointSpec pivot;
        pivot.body_b = crank;
        pivot.value_at_assembly = 90.0;  // degrees, as the caller gives it
        crank_pivot = m.add_joint(pivot);
        JointSpec crank_rod;
        crank_rod.body_a = crank;
        crank_rod.body_b = rod;
        crank_rod.anchor_a = Vec3(0, 50, 0);
        m.add_joint(crank_rod);
        JointSpec rod_slider;
        rod_slider.body_a = rod;
        rod_slider.body_b = slider;
        rod_slider.anchor_a = Vec3(x, -50, 0);
        m.add_joint(rod_slider);
        JointSpec track;
        track.type = JointType::Prismatic;
        track.body_b = slider;
        track.anchor_a = Vec3(x, 0, 0);
        track.axis_a = Vec3::UnitX();
        m.add_joint(track);
    }
};

}  // namespace kj
