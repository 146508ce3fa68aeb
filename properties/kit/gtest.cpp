// The kit's tests (quatref/kit/gtest.hpp): registered at static-init time,
// one GoogleTest test per vector file and per law, each run in its own
// process by CTest (gtest_discover_tests), so each does only its own work.
#include <quatref/kit/gtest.hpp>

#include <quatref/vectors/check.hpp>

#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace quatref::kit {

namespace {

namespace fs = std::filesystem;

/// Failures listed in a test's message; the rest are counted.
constexpr std::size_t shown_failures = 10;

/// GoogleTest filters split on ':' and '-', so a suite keeps [A-Za-z0-9_] only.
std::string identifier(const std::string& s) {
    std::string r = s.empty() ? "subject" : s;
    for (char& c : r)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return r;
}

std::string describe(vec::subject& s) {
    return s.name() + " " + s.version() + " (" + s.convention().str() + ")";
}

/// Where QUATREF_CONFORMANCE_TESTS stands: failures are reported there, in
/// the user's test file, rather than in this one.
struct origin {
    const char* file;
    int line;
};

class vector_file_test : public testing::Test {
public:
    vector_file_test(subject_factory make, fs::path file, origin at) : make_(make), file_(std::move(file)), at_(at) {}

    void TestBody() override {
        const auto s = make_();
        vec::check_report rep;
        try {
            rep = vec::run_check(*s, {file_});
        } catch (const std::exception& e) {
            ADD_FAILURE_AT(at_.file, at_.line) << "cannot check " << file_.string() << ": " << e.what();
            return;
        }
        // One line per operation; the operations the adapter lacks, by name.
        std::ostringstream summary;
        std::string missing;
        for (const auto& [key, flags] : rep.cells) {
            const vec::cell& c = flags.at("*");
            if (c.run == 0 && c.not_available > 0) {
                missing += (missing.empty() ? "" : ", ") + key.substr(0, key.find(" ["));
                continue;
            }
            summary << "  " << key << ": " << c.run << " run, " << c.passed << " passed, " << c.failed << " failed; worst "
                    << c.worst << " " << c.unit;
            // Above the group's budget yet passed: tests with budgets of their own (exp, propagate, ...).
            if (c.failed == 0 && c.worst > c.budget) summary << " (within each test's own budget)\n";
            else summary << " (budget " << c.budget << " " << c.unit << ")\n";
        }
        const std::string who = describe(*s);
        if (!rep.failures.empty()) {
            std::ostringstream os;
            os << who << " fails " << rep.failures.size() << " of " << rep.run() << " tests of " << file_.string()
               << ":\n";
            for (std::size_t i = 0; i < rep.failures.size() && i < shown_failures; ++i) {
                const vec::failure& f = rep.failures[i];
                os << "  " << f.what << "\n    test " << f.id;
                for (const auto& fl : f.flags) os << " " << fl;
                if (!f.comment.empty()) os << " (" << f.comment << ")";
                os << "\n    inputs " << f.inputs << "\n";
            }
            if (rep.failures.size() > shown_failures) os << "  ... and " << rep.failures.size() - shown_failures << " more\n";
            os << summary.str();
            if (!missing.empty()) os << "  not available: " << missing << "\n";
            ADD_FAILURE_AT(at_.file, at_.line) << os.str();
            return;
        }
        if (!missing.empty())
            GTEST_SKIP() << who << ": not available: " << missing << (rep.run() > 0 ? "; the rest passed:\n" : "\n")
                         << summary.str();
        // A subject checked on nothing has not passed: a convention with no
        // vectors is a failure, not a skip (issue 17), so that a suite cannot
        // go green having compared no value.
        if (rep.run() == 0) {
            ADD_FAILURE_AT(at_.file, at_.line) << who << ": " << file_.string() << " has no tests in this convention ("
                                               << rep.tests_skipped_convention << " in others): nothing was checked";
            return;
        }
        std::cout << who << ", " << file_.filename().string() << ":\n" << summary.str();
        RecordProperty("tests", static_cast<int>(rep.run()));
    }

private:
    subject_factory make_;
    fs::path file_;
    origin at_;
};

class law_test : public testing::Test {
public:
    law_test(subject_factory make, std::string law, origin at) : make_(make), law_(std::move(law)), at_(at) {}

    void TestBody() override {
        prop::run_options o;
        try {
            o = prop::options_from_environment();
        } catch (const std::exception& e) {
            ADD_FAILURE_AT(at_.file, at_.line) << e.what();
            return;
        }
        o.only = {law_};
        const auto s = make_();
        const auto r = prop::run_on_subject(*s, o);
        if (r.size() != 1) {
            ADD_FAILURE_AT(at_.file, at_.line) << "no law " << law_;
            return;
        }
        if (r[0].st == prop::law_result::status::skipped) GTEST_SKIP() << describe(*s) << ": " << r[0].message;
        if (r[0].st != prop::law_result::status::passed) {
            ADD_FAILURE_AT(at_.file, at_.line) << describe(*s) << " breaks " << law_ << ":\n" << r[0].message;
            return;
        }
        RecordProperty("cases", r[0].cases);
    }

private:
    subject_factory make_;
    std::string law_;
    origin at_;
};

/// Stands for tests that could not be registered (no vectors folder, ...).
class setup_error_test : public testing::Test {
public:
    setup_error_test(std::string why, origin at) : why_(std::move(why)), at_(at) {}
    void TestBody() override { ADD_FAILURE_AT(at_.file, at_.line) << why_; }

private:
    std::string why_;
    origin at_;
};

template <class Make>
void add(const std::string& suite, const std::string& name, origin at, Make make) {
    testing::RegisterTest(suite.c_str(), name.c_str(), nullptr, nullptr, at.file, at.line,
                          [make]() -> testing::Test* { return make(); });
}

}  // namespace

std::string vectors_location(const char* compiled_default) {
    if (const char* v = std::getenv("QUATREF_VECTORS"); v && *v) return v;
    return compiled_default ? compiled_default : "";
}

int register_conformance_tests(subject_factory make, const char* compiled_default_vectors, const char* file, int line) {
    const std::string base = identifier(make()->name());
    const origin at{file, line};
    int n = 0;

    const std::string suite_v = base + "_vectors";
    const std::string where = vectors_location(compiled_default_vectors);
    try {
        if (where.empty()) throw std::runtime_error("no vectors folder: set QUATREF_VECTORS");
        for (const auto& f : vec::vector_files(where)) {
            add(suite_v, identifier(f.stem().string()), at, [make, f, at] { return new vector_file_test(make, f, at); });
            ++n;
        }
    } catch (const std::exception& e) {
        const std::string why = std::string(e.what()) + " (QUATREF_VECTORS or the installed share/quatref/vectors)";
        add(suite_v, "vector_files", at, [why, at] { return new setup_error_test(why, at); });
        ++n;
    }

    const std::string suite_l = base + "_laws";
    for (const auto& l : prop::catalogue()) {
        const std::string law = l.name;
        add(suite_l, law, at, [make, law, at] { return new law_test(make, law, at); });
        ++n;
    }
    return n;
}

}  // namespace quatref::kit
