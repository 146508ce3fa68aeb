// libFuzzer harness: the vector-file reader and checker (check.hpp,
// run_check) on arbitrary file contents, with a subject that answers every
// call with the right number of outputs (copies of its first input), so that
// the parsed expected and exact values are measured too. Any content is
// either checked or refused with vector_file_error (a one-line message that
// names the file); any other exception, or a crash, is a bug.
#include <quatref/vectors/catalogue.hpp>
#include <quatref/vectors/check.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace vec = quatref::vec;

class echo_subject final : public vec::subject {
public:
    std::string name() const override { return "echo"; }
    std::string version() const override { return "1"; }
    vec::convention_spec convention() const override { return {}; }
    vec::call_result call(const std::string& op, const vec::values& in) override {
        const auto& info = vec::operation(op);
        vec::values out;
        for (const auto& o : info.outputs) {
            std::vector<double> v(vec::size_of(o.second), 0.5);
            for (std::size_t i = 0; i < v.size() && !in.empty() && i < in[0].size(); ++i) v[i] = in[0][i];
            out.push_back(v);
        }
        return {vec::call_result::status::ok, out, {}};
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/quatref-fuzz-vector-" + std::to_string(getpid()) + ".json";
    static const int removed_at_exit = std::atexit([] { std::remove(path.c_str()); });
    (void)removed_at_exit;
    {
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    echo_subject s;
    try {
        (void)vec::run_check(s, {path});
    } catch (const vec::vector_file_error& e) {
        if (std::string(e.what()).find(path) == std::string::npos) std::abort();  // must name the file
    } catch (...) {
        std::abort();
    }
    return 0;
}
