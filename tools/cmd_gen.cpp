// `quatref gen`: write certified golden vectors (vectors/README.md).
#include "cli.hpp"

#include <quatref/vectors/generate.hpp>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace quatref::cli {

namespace {

/// The source tree's commit, from git, or "unknown".
std::string source_commit() {
    const std::string cmd = std::string("git -C '") + QUATREF_SOURCE_DIR + "' rev-parse HEAD 2>/dev/null";
    std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
    if (!p) return "unknown";
    std::array<char, 128> buf{};
    std::string out;
    while (fgets(buf.data(), buf.size(), p.get())) out += buf.data();
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out.size() == 40 ? out : "unknown";
}

}  // namespace

int cmd_gen(int argc, char** argv) {
    vec::gen_options opt;
    bool out_given = false, commit_given = false;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--level") {
            opt.level = static_cast<int>(parse_long(a, option_value(argc, argv, i)));
            if (opt.level != 1 && opt.level != 2) throw usage_error("--level must be 1 or 2");
        } else if (a == "--out") {
            opt.out_dir = option_value(argc, argv, i);
            out_given = true;
        } else if (a == "--seed") {
            opt.seed = parse_u64(a, option_value(argc, argv, i));
        } else if (a == "--count") {
            opt.count = parse_long(a, option_value(argc, argv, i));
            if (opt.count <= 0) throw usage_error("--count must be positive");
        } else if (a == "--shard") {
            const std::string v = option_value(argc, argv, i);
            const auto slash = v.find('/');
            if (slash == std::string::npos) throw usage_error("--shard wants I/N, e.g. 0/4");
            opt.shard_index = static_cast<int>(parse_long(a, v.substr(0, slash)));
            opt.shard_count = static_cast<int>(parse_long(a, v.substr(slash + 1)));
            if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
                throw usage_error("--shard I/N needs 0 <= I < N");
        } else if (a == "--family") {
            const std::string f = option_value(argc, argv, i);
            bool known = false;
            for (const auto& k : vec::families()) known |= k == f;
            if (!known) throw usage_error("unknown family '" + f + "'");
            opt.families.push_back(f);
        } else if (a == "--precision") {
            const std::string v = option_value(argc, argv, i);
            if (v == "binary64") opt.binary32 = 0;
            else if (v == "binary32") opt.binary32 = 2;
            else if (v == "all") opt.binary32 = 1;
            else throw usage_error("--precision must be binary64, binary32 or all");
        } else if (a == "--commit") {
            opt.commit = option_value(argc, argv, i);
            commit_given = true;
        } else {
            throw usage_error("unknown option " + a);
        }
    }
    if (!out_given) {
        if (opt.level != 1) throw usage_error("level 2 needs --out DIR (it is never written into vectors/)");
        opt.out_dir = std::filesystem::path(QUATREF_SOURCE_DIR) / "vectors";
    }
    if (!commit_given) opt.commit = source_commit();
    std::filesystem::create_directories(opt.out_dir);
    const bool tty = isatty(fileno(stdout)) && isatty(fileno(stderr));
    if (tty)
        opt.progress = [](long done, long total) {
            if (done % 200 == 0 || done == total) {
                const int width = 40, filled = static_cast<int>(width * done / std::max(total, 1L));
                std::fprintf(stderr, "\r[%s%s] %ld/%ld", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                             std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total);
                if (done == total) std::fputc('\n', stderr);
            }
        };
    long tests = 0, left_out = 0;
    for (const auto& s : vec::generate(opt)) {
        std::printf("%-18s %6ld tests  (%ld uncertified cases left out)  %s\n", s.family.c_str(), s.tests,
                    s.uncertified, s.file.string().c_str());
        for (const auto& [why, n] : s.uncertified_reasons) std::printf("    left out: %ld x %s\n", n, why.c_str());
        tests += s.tests;
        left_out += s.uncertified;
    }
    std::printf("%ld tests written, %ld cases left out\n", tests, left_out);
    return 0;
}

}  // namespace quatref::cli
