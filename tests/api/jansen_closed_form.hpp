// Jansen's leg by circle intersections, with the Strandbeest URDF's own dimensions (mm, crossbar
// frame, x-z plane): the independent reference of the Strandbeest tests.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <complex>

namespace kjtest {

// Points of the plane (x, z) as complex numbers x + i z.
using Point = std::complex<double>;

struct JansenLeg {
    Point crank_centre{0.0, 78.0};
    Point pivot{-380.0, 0.0};      // on the frame bar (leg 1; leg 2 is its mirror image)
    double crank = 150.0;          // m
    double crank_to_top = 500.0;   // bar j: crank pin to the triangle's top joint
    double crank_to_knee = 619.0;  // bar k: crank pin to the knee
    double knee_to_pivot = 393.0;  // bar c
    double bar_f = 394.0;
    // Rigid triangles, in their links' own (x, z): top joint at 0, pivot and lower corner.
    Point triangle_pivot{-297.8, 289.2};
    Point triangle_corner{0.0, 558.0};
    // The foot link: knee at 0, the joint with bar f, and the foot.
    Point foot_link_joint{362.4, -58.2};
    Point foot{0.0, 490.0};
};

// The two intersections of circle (p, rp) with circle (q, rq).
inline std::array<Point, 2> circle_intersections(Point p, double rp, Point q, double rq) {
    const double d = std::abs(q - p);
    const double along = (rp * rp - rq * rq + d * d) / (2 * d);
    const double across = std::sqrt(std::max(0.0, rp * rp - along * along));
    const Point u = (q - p) / d;
    const Point base = p + along * u;
    const Point normal = u * Point(0.0, 1.0);
    return {base + across * normal, base - across * normal};
}

// Where a link point lands, the link placed by two of its points (local a, b at world A, B).
inline Point place(Point local_a, Point local_b, Point world_a, Point world_b, Point local_point) {
    const Point turn = (world_b - world_a) / (local_b - local_a);
    return world_a + (turn / std::abs(turn)) * (local_point - local_a);
}

// Follows one assembly branch through crank angles by continuity: each intersection is the one
// nearest the last. The branch at the first angle is chosen by `choice` (three bits).
class JansenFoot {
public:
    JansenFoot(const JansenLeg& leg, int choice) : leg_(leg), choice_(choice) {}

    // Foot of leg 1 at crank angle phi (rad, about +y: the pin at centre + crank (sin, cos)).
    Point at(double phi) {
        const Point pin = leg_.crank_centre + leg_.crank * Point(std::sin(phi), std::cos(phi));
        const Point top = pick(0, circle_intersections(pin, leg_.crank_to_top, leg_.pivot, std::abs(leg_.triangle_pivot)));
        const Point knee = pick(1, circle_intersections(pin, leg_.crank_to_knee, leg_.pivot, leg_.knee_to_pivot));
        const Point corner = place(0.0, leg_.triangle_pivot, top, leg_.pivot, leg_.triangle_corner);
        const Point joint = pick(2, circle_intersections(corner, leg_.bar_f, knee, std::abs(leg_.foot_link_joint)));
        started_ = true;
        return place(0.0, leg_.foot_link_joint, knee, joint, leg_.foot);
    }

private:
    Point pick(int k, const std::array<Point, 2>& candidates) {
        const int i = !started_ ? (choice_ >> k) & 1 : std::abs(candidates[0] - last_[k]) <= std::abs(candidates[1] - last_[k]) ? 0 : 1;
        last_[k] = candidates[i];
        return candidates[i];
    }

    JansenLeg leg_;
    int choice_;
    bool started_ = false;
    Point last_[3];
};

}  // namespace kjtest
