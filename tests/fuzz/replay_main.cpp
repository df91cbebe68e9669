// Replays fuzz inputs without libFuzzer: each argument is a file or a folder of files, run through the
// target's LLVMFuzzerTestOneInput in name order. The test command runs the kept corpus and every input
// that once failed this way, with any compiler, under the sanitizers of the build.
// KJ_FUZZ_SLOWEST=N prints the N slowest inputs with their times, to find what bounds a campaign's speed.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);

int main(int argc, char** argv) {
    LLVMFuzzerInitialize(&argc, &argv);
    std::vector<std::filesystem::path> inputs;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path path(argv[i]);
        if (std::filesystem::is_directory(path)) {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
                if (entry.is_regular_file()) inputs.push_back(entry.path());
            }
        } else if (std::filesystem::is_regular_file(path)) {
            inputs.push_back(path);
        } else {
            std::fprintf(stderr, "no such file or folder: %s\n", argv[i]);
            return 2;
        }
    }
    std::sort(inputs.begin(), inputs.end());
    const char* slowest_setting = std::getenv("KJ_FUZZ_SLOWEST");
    const size_t slowest = slowest_setting ? std::strtoul(slowest_setting, nullptr, 10) : 0;
    std::vector<std::pair<double, std::string>> times;
    double total_s = 0;
    for (const auto& path : inputs) {
        std::ifstream file(path, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        const auto start = std::chrono::steady_clock::now();
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        total_s += seconds;
        if (slowest > 0) times.emplace_back(seconds, path.string());
    }
    std::printf("replayed %zu inputs in %.2f s\n", inputs.size(), total_s);
    std::sort(times.rbegin(), times.rend());
    for (size_t i = 0; i < std::min(slowest, times.size()); ++i) std::printf("%10.4f s  %s\n", times[i].first, times[i].second.c_str());
    return inputs.empty() ? 1 : 0;
}
