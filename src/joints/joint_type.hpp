// A joint type is a constraint function: its residual rows and their Jacobian blocks.
// The solver sees joint types only through this table.
#pragma once

#include "../joint_model.hpp"

namespace kj {

constexpr int kMaxJointRows = 6;  // five structural rows plus one drive or limit row

// Rows of one joint. Columns of each block are the body increment [dp (mm), L * dtheta (mm)],
// so that every row, angular rows scaled by the length scale L, is measured in mm.
struct RowBlock {
    int count = 0;
    Eigen::Matrix<double, kMaxJointRows, 1> residual;
    Eigen::Matrix<double, kMaxJointRows, 6> jac_a;
    Eigen::Matrix<double, kMaxJointRows, 6> jac_b;
};

struct JointValueRow {
    double value = 0.0;      // raw coordinate: rad (revolute, wrapped) or mm (prismatic)
    double row_scale = 1.0;  // mm per unit of value in the row below
    Eigen::Matrix<double, 1, 6> jac_a;
    Eigen::Matrix<double, 1, 6> jac_b;
};

struct JointTypeOps {
    const char* name;
    int structural_rows;   // rows that hold the joint together (also its Grubler count)
    int coordinate_count;  // DOF the joint leaves free
    bool drivable;         // has a scalar value that drives and limits act on
    // Freeze the assembly references from the current world frames of A and B.
    void (*freeze)(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& out);
    // Append the structural rows.
    void (*structure)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, RowBlock& out);
    // The scalar value and its Jacobian row (drivable types only).
    void (*value_row)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, JointValueRow& out);
    // The free coordinates for reporting (rad or mm), relative to the assembled pose; returns how many.
    int (*coordinates)(const JointGeometry& g, const Frame& a, const Frame& b, double out[3]);
};

const JointTypeOps& joint_type_ops(JointType type);

}  // namespace kj
