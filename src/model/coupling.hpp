// A coupling: an exact linear equation between the values of two joints, value_b = ratio * value_a +
// offset (gears, racks and pinions, linkages that mimic a joint). The solver holds it as one more
// structural row, spanning the up to four bodies of the two joints.
#pragma once

#include <string>

namespace kj {

enum class CouplingType : int {
    Linear = 0,         // any two joints with a value: ratio in b's caller unit per a's
    Gear = 1,           // two turning joints: ratio = turn of b per turn of a (signed)
    RackAndPinion = 2,  // a turning joint a, a sliding joint b: mm of slide per turn
};
constexpr int kCouplingTypeCount = 3;

// As the caller gave it: ratio in b's caller unit per a's (deg or mm), except a rack and pinion's,
// which is mm of slide per turn of the pinion; offset in b's caller unit.
struct CouplingSpec {
    std::string name;
    CouplingType type = CouplingType::Linear;
    int joint_a = 0;
    int joint_b = 0;
    double ratio = 1.0;
    double offset = 0.0;
    int coordinate_a = -1;  // -1: joint_a's value; else its scalar coordinate (Model::coordinate_slot)
    int coordinate_b = -1;
};

// The spec and its equation in core units (rad or mm) between two coordinate slots:
// value of slot_b = ratio * value of slot_a + offset.
struct Coupling {
    CouplingSpec spec;
    int slot_a = 0;
    int slot_b = 0;
    double ratio = 1.0;
    double offset = 0.0;
};

// "linear", "gear", "rack_and_pinion", as the file formats spell them; null for a number outside the list.
const char* coupling_type_name(CouplingType type);
// The type a file names; false if none is.
bool find_coupling_type(const std::string& name, CouplingType* out_type);

}  // namespace kj
