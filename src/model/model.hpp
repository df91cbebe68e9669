// The model: the bodies, joints, coordinate slots, couplings and settings the caller defined.
// Constant to everything that solves: solve, assembly, validation and the inverse queries take a
// `const Model&` and change only the State. Mechanism (mechanism.hpp) is the one writer.
#pragma once

#include "../joints/joint_model.hpp"
#include "coupling.hpp"
#include "settings.hpp"
#include "state.hpp"

#include <string>
#include <unordered_map>
#include <vector>

namespace kj {

// A body of the model. Where it is now is the State (State::poses).
struct Body {
    std::string name;
    bool fixed = false;
    Pose assembled_pose;  // as the caller gave it when adding the body (the rotation's length too)
};

// find_body and find_joint: no body or joint has the name (-1 is the world's index).
constexpr int kNotFound = -2;

class Model {
public:
    const std::vector<Body>& bodies() const { return bodies_; }
    const std::vector<Joint>& joints() const { return joints_; }
    const std::vector<Coupling>& couplings() const { return couplings_; }
    // Per slot (State::joint_states' index): slot j < joints().size() is joint j's value, then the
    // other scalar coordinates of cylindrical and planar joints (src/joints/joint_model.hpp).
    const std::vector<CoordinateSlot>& coordinate_slots() const { return slots_; }
    // Per joint: the number of couplings it takes part in.
    const std::vector<int>& joint_coupling_counts() const { return joint_coupling_counts_; }
    const SolverSettings& settings() const { return settings_; }

    int find_body(const std::string& name) const;   // kNotFound if absent
    int find_joint(const std::string& name) const;  // kNotFound if absent
    // The one check of each index, worded once: throws OutOfRange naming `what` and the count.
    void require_body(int body, const char* what) const;          // a body, not the world
    void check_body_reference(int body, const char* what) const;  // a body, or the world (-1)
    void require_joint(int joint) const;
    void require_coupling(int coupling) const;

    // The slot of a joint's scalar coordinate `coordinate` (kj_joint_state.coordinates' index); throws
    // OutOfRange naming the joint's scalar coordinates when it is none of them.
    int coordinate_slot(int joint, int coordinate) const;
    // The slot of a joint's value for the calls that take a joint alone: refused (InvalidState, naming
    // `per_coordinate_call`) for a joint with several scalar coordinates.
    int value_slot(int joint, const char* per_coordinate_call) const;
    // Throws what setting this drive would (value in the slot's caller unit, deg or mm).
    void check_drive(int slot, double value) const;
    // Throws what setting this target would.
    void check_target(const Target& target) const;

    // Bumped whenever bodies or joints are added or a body is fixed or freed: the solver re-analyses
    // the pattern.
    unsigned topology_version() const { return topology_version_; }
    // Bumped whenever the model's part of the rows changes (limits, settings); the drives' part is
    // the State's (rows_version(model, state) adds both).
    unsigned rows_version() const { return rows_version_; }

private:
    friend class Mechanism;
    std::vector<Body> bodies_;
    std::vector<Joint> joints_;
    std::vector<Coupling> couplings_;
    std::vector<CoordinateSlot> slots_;
    std::vector<int> joint_coupling_counts_;
    std::unordered_map<std::string, int> body_names_, joint_names_;  // named ones: lookups in constant time
    SolverSettings settings_;
    unsigned topology_version_ = 0;
    unsigned rows_version_ = 0;
};

}  // namespace kj
