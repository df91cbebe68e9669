// What to draw of a mechanism (docs/editor.md, "Debug draw"): line segments, points and short labels
// in world coordinates, each with what it depicts and how it stands, as Box2D's debug draw and
// MuJoCo's visualiser hand an engine its shapes. Every front end draws the same lines.
#pragma once

#include "../model/model.hpp"
#include "../model/state.hpp"

namespace kj {

// What a segment, point or label depicts (kj.h's KJ_DRAW_*).
enum class DrawKind : int {
    Axis = 1,        // a joint's axis or axes
    Symbol = 2,      // its symbol: a revolute's disc and needle, a spherical's rings, a slide's end marks
    Limit = 3,       // its limits: a revolute's arc, a slide's end ticks
    Connector = 4,   // a body's origin to its anchor
    Gap = 5,         // anchor A to anchor B of a joint that is open
    Target = 6,      // a target's crosshair and its point
    TargetLine = 7,  // the target to the link's point
    Anchor = 8,      // a joint's anchor point
    Value = 9,       // a label: a joint's value
};

// How it stands (kj.h's KJ_STYLE_* bits).
enum DrawStyle : int {
    kStyleBodyA = 1,         // on body A's side
    kStyleBodyB = 2,         // on body B's side
    kStyleNearLimit = 4,     // a coordinate within the near share of its range from a limit, at it or beyond
    kStyleOpen = 8,          // the joint's residual is over the tolerance
    kStyleUnreachable = 16,  // a target its link does not meet
    kStyleDriven = 32,       // the joint has an active coordinate
};

struct DrawOptions {
    double symbol_mm = 0.0;    // a symbol's size; 0: a tenth of the length scale
    double near_share = 0.05;  // "near a limit": within this share of the limits' range
    bool connectors = true;
    bool labels = true;
};

class DrawSink {
public:
    virtual ~DrawSink() = default;
    virtual void segment(const Vec3& from, const Vec3& to, DrawKind kind, int style, int joint, int body) = 0;
    virtual void point(const Vec3& at, DrawKind kind, int style, int joint, int body) = 0;
    virtual void label(const Vec3& at, DrawKind kind, int style, int joint, int body, const char* text) = 0;
};

// Everything of the mechanism at the state's pose into `sink`, joint by joint, then the targets.
void debug_draw(const Model& model, const State& state, const DrawOptions& options, DrawSink& sink);

}  // namespace kj
