// The reference mechanisms ship as files under examples/mechanisms/: each must be exactly what the
// builders of examples/reference_mechanisms.c save today (KJ_UPDATE_EXAMPLES=1 rewrites them).
#include "support.hpp"

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#ifndef KJ_EXAMPLES_DIR
#error "KJ_EXAMPLES_DIR must name examples/mechanisms"
#endif

namespace kjtest {
namespace {

std::string saved(kj_mechanism_id m) {
    size_t needed = 0;
    kj_mechanism_save_json(m, nullptr, 0, &needed);
    std::string text(needed, '\0');
    EXPECT_EQ(kj_mechanism_save_json(m, text.data(), text.size(), &needed), KJ_OK);
    text.resize(needed - 1);
    return text + "\n";
}

void check_file(const std::string& name, const std::function<kj_status(kj_mechanism_id)>& build) {
    MechanismHandle m;
    ASSERT_EQ(build(m), KJ_OK) << kj_last_error_message();
    const std::string expected = saved(m);
    const std::string path = std::string(KJ_EXAMPLES_DIR) + "/" + name + ".json";
    if (std::getenv("KJ_UPDATE_EXAMPLES")) std::ofstream(path) << expected;
    std::ifstream in(path);
    ASSERT_TRUE(in) << path << " is missing";
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), expected) << path << " is stale: rerun with KJ_UPDATE_EXAMPLES=1";
    kj_mechanism_id loaded = KJ_NULL_MECHANISM;
    char error[512];
    ASSERT_EQ(kj_mechanism_load_json(text.str().data(), text.str().size(), &loaded, error, sizeof error), KJ_OK) << error;
    EXPECT_TRUE(solve(loaded).converged) << name;
    kj_mechanism_destroy(loaded);
}

TEST(ExampleFiles, MatchTheReferenceBuilders) {
    check_file("delta19", [](kj_mechanism_id m) {
        kjref_delta19 d;
        return kjref_build_delta19(m, &d);
    });
    check_file("fourbar", [](kj_mechanism_id m) {
        kjref_fourbar f;
        return kjref_build_fourbar(m, 1, &f);
    });
    check_file("slidercrank", [](kj_mechanism_id m) {
        kjref_slidercrank s;
        return kjref_build_slidercrank(m, &s);
    });
    check_file("gripper", [](kj_mechanism_id m) {
        kjref_gripper g;
        return kjref_build_gripper(m, &g);
    });
    check_file("scissor_1", [](kj_mechanism_id m) {
        kjref_scissor s;
        return kjref_build_scissor(m, 1, &s);
    });
    check_file("scissor_10", [](kj_mechanism_id m) {
        kjref_scissor s;
        return kjref_build_scissor(m, 10, &s);
    });
}

}  // namespace
}  // namespace kjtest
