// `quatref props`: the laws of properties/ on a subject or on the reference.
#include "cli.hpp"

#include <quatref/vectors/exec_subject.hpp>
#include <quatref/properties/suite.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace quatref::cli {

int cmd_props(int argc, char** argv) {
    subject_options so;
    prop::run_options o = prop::options_from_environment();
    bool list = false;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (so.parse(argc, argv, i)) continue;
        if (a == "--level") {
            const long l = parse_long(a, option_value(argc, argv, i));
            if (l != 1 && l != 2) throw usage_error("--level must be 1 or 2");
            o.level = static_cast<int>(l);
        } else if (a == "--seed") o.seed = parse_u64(a, option_value(argc, argv, i));
        else if (a == "--cases") {
            const long n = parse_long(a, option_value(argc, argv, i));
            if (n <= 0) throw usage_error("--cases must be positive");
            o.cases = static_cast<int>(n);
        } else if (a == "--law") o.only.push_back(option_value(argc, argv, i));
        else if (a == "--list") list = true;
        else throw usage_error("unknown option " + a);
    }
    const auto laws = prop::catalogue(true);
    if (list) {
        for (const auto& l : laws) std::printf("%-40s %-17s %s\n", l.name.c_str(), l.group.c_str(), l.statement.c_str());
        return 0;
    }
    for (const auto& name : o.only) {
        bool known = false;
        for (const auto& l : laws) known = known || l.name == name;
        if (!known) throw usage_error("unknown law '" + name + "' (quatref props --list)");
    }
    std::vector<prop::law_result> r;
    std::string name;
    try {
        if (so.impl == "reference-mpfr" || so.impl == "reference-cpp_bin_float") {
            const auto c = vec::parse_convention(so.convention);
            r = prop::run_on_reference(so.impl.substr(10), c, o);
            name = so.impl + " (" + c.str() + ")";
        } else {
            so.require_one("props (or --impl reference-mpfr, reference-cpp_bin_float)");
            const auto s = so.make();
            name = s->name();
            r = prop::run_on_subject(*s, o);
        }
    } catch (const usage_error&) {
        throw;
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "quatref props: %s\n", e.what());
        return 2;
    }
    std::printf("level %d, seed %llu\n", o.level, static_cast<unsigned long long>(o.seed));
    std::fputs(prop::report(name, r).c_str(), stdout);
    return prop::all_passed(r) ? 0 : 1;
}

}  // namespace quatref::cli
