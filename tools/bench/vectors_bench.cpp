// Benchmarks of the golden-vector machinery (Google Benchmark; run
// .build/tools/quatref_vectors_bench). Reported side by side in one run:
//   BM_Backend/<op>/mpfr vs .../cpp_bin_float  one backend's evaluation of one case
//   BM_Certify/<op>                             both backends + certification (what gen does)
//   BM_CheckLevel1/<subject>                     the whole committed level-1 set through a subject
// Items per second are cases (or tests) per second.
#include <quatref/vectors/cases.hpp>
#include <quatref/vectors/check.hpp>
#include <quatref/vectors/evaluate.hpp>
#include <quatref/vectors/exec_subject.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace quatref::vec;

std::vector<test_case> sample(const std::string& op) {
    auto cases = build_cases(operation(op), convention_spec{}, 42, 64, false);
    std::vector<test_case> ok;
    for (auto& c : cases) {
        try {
            compute_with(backend::mpfr, c);
            ok.push_back(c);
        } catch (const std::exception&) {
        }
    }
    return ok;
}

void BM_Backend(benchmark::State& st, std::string op, backend b) {
    const auto cases = sample(op);
    std::size_t i = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(compute_with(b, cases[i++ % cases.size()]));
    }
    st.SetItemsProcessed(static_cast<long>(st.iterations()));
}

void BM_Certify(benchmark::State& st, std::string op) {
    const auto cases = sample(op);
    std::size_t i = 0;
    for (auto _ : st) benchmark::DoNotOptimize(evaluate(cases[i++ % cases.size()]));
    st.SetItemsProcessed(static_cast<long>(st.iterations()));
}

void BM_CheckLevel1(benchmark::State& st, std::string which) {
    const auto files = vector_files(std::filesystem::path(QUATREF_SOURCE_DIR) / "vectors");
    long tests = 0;
    for (auto _ : st) {
        std::unique_ptr<subject> s;
        if (which == "python-exec") {
            exec_options eo;
            eo.command = std::string("/usr/bin/python3 ") + QUATREF_SOURCE_DIR + "/tools/adapters/python_example.py";
            s = make_exec_subject(eo);
        } else {
            s = make_builtin_subject(which);
        }
        const check_report r = run_check(*s, files);
        tests += r.run() + static_cast<long>(r.cells.size());
    }
    st.SetItemsProcessed(tests);
}

const int registered = [] {
    for (const char* op : {"product", "to_matrix", "from_matrix", "rotate", "to_axis_angle", "slerp", "propagate", "log"}) {
        benchmark::RegisterBenchmark((std::string("BM_Backend/") + op + "/mpfr").c_str(), BM_Backend, op, backend::mpfr);
        benchmark::RegisterBenchmark((std::string("BM_Backend/") + op + "/cpp_bin_float").c_str(), BM_Backend, op,
                                     backend::cpp_bin_float);
        benchmark::RegisterBenchmark((std::string("BM_Certify/") + op).c_str(), BM_Certify, op);
    }
    for (const char* s : {"reference-double", "naive", "python-exec"})
        benchmark::RegisterBenchmark((std::string("BM_CheckLevel1/") + s).c_str(), BM_CheckLevel1, s)
            ->Unit(benchmark::kMillisecond);
    return 0;
}();

}  // namespace

BENCHMARK_MAIN();
