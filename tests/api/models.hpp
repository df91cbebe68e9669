// The importer suites' helpers: the third-party models of tests/models, and lookups by name.
#pragma once

#include "support.hpp"

#include <fstream>
#include <sstream>
#include <string>

#ifndef KJ_MODELS_DIR
#error "KJ_MODELS_DIR must name tests/models"
#endif

namespace kjtest {

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in) << path;
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string read_model(const std::string& relative) { return read_text(std::string(KJ_MODELS_DIR) + "/" + relative); }

inline int32_t joint_named(kj_mechanism_id m, const std::string& name) {
    int32_t j = -1;
    EXPECT_EQ(kj_mechanism_find_joint(m, name.c_str(), &j), KJ_OK) << name;
    return j;
}

inline int32_t body_named(kj_mechanism_id m, const std::string& name) {
    int32_t b = -1;
    EXPECT_EQ(kj_mechanism_find_body(m, name.c_str(), &b), KJ_OK) << name;
    return b;
}

inline kj_mechanism_id import_urdf(const std::string& text) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[2048];
    EXPECT_EQ(kj_mechanism_import_urdf(text.data(), text.size(), &m, notes, sizeof notes), KJ_OK) << notes;
    return m;
}

inline void set_tolerance(kj_mechanism_id m, double tolerance_mm) {
    kj_solver_settings s;
    kj_mechanism_get_solver_settings(m, &s);
    s.tolerance_mm = tolerance_mm;
    EXPECT_EQ(kj_mechanism_set_solver_settings(m, &s), KJ_OK);
}

// Drake's Strandbeest: the file's 12-digit pi tilts the mirrored legs' axes by 2e-12 rad, so no pose
// of the file as written closes better than about 5e-10 mm: the tests ask for 1e-8 mm (see
// StrandbeestFile.ClosesToRoundoffOnlyWithPiInFull).
constexpr double kFileTolerance = 1e-8;

}  // namespace kjtest
