#include "cli.hpp"

#include <quatref/vectors/exec_subject.hpp>
#include <quatref/vectors/subject.hpp>

#include <filesystem>
#include <system_error>

namespace quatref::cli {

std::string default_vectors_dir() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto installed = exe.parent_path().parent_path() / "share" / "quatref" / "vectors";
        if (std::filesystem::exists(installed / "MANIFEST.sha256", ec)) return installed.string();
    }
    return (std::filesystem::path(QUATREF_SOURCE_DIR) / "vectors").string();
}

bool subject_options::parse(int argc, char** argv, int& i) {
    const std::string a = argv[i];
    if (a == "--impl") impl = option_value(argc, argv, i);
    else if (a == "--exec") exec = option_value(argc, argv, i);
    else if (a == "--convention") convention = option_value(argc, argv, i);
    else if (a == "--contract") contract = option_value(argc, argv, i);
    else if (a == "--timeout") {
        timeout = static_cast<double>(parse_long(a, option_value(argc, argv, i)));
        if (timeout <= 0) throw usage_error("--timeout must be positive (seconds)");
    } else return false;
    return true;
}

void subject_options::require_one(const char* command) const {
    if (impl.empty() != exec.empty()) return;
    std::string names;
    for (const auto& n : vec::builtin_subject_names()) names += (names.empty() ? "" : ", ") + n;
    throw usage_error(std::string(command) + " needs exactly one of --impl NAME (built-in: " + names + ") or --exec 'COMMAND'");
}

namespace {
/// A subject checked under a contract given on the command line.
class contracted final : public vec::subject {
public:
    contracted(std::unique_ptr<vec::subject> s, vec::contract_spec c) : s_(std::move(s)), c_(c) {}
    std::string name() const override { return s_->name(); }
    std::string version() const override { return s_->version(); }
    vec::convention_spec convention() const override { return s_->convention(); }
    vec::contract_spec contract() const override { return c_; }
    vec::call_result call(const std::string& op, const vec::values& in) override { return s_->call(op, in); }

private:
    std::unique_ptr<vec::subject> s_;
    vec::contract_spec c_;
};
}  // namespace

std::unique_ptr<vec::subject> subject_options::make() const {
    if (contract.empty()) return make_declared();
    vec::contract_spec c;
    try {
        c = vec::parse_contract(contract);
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    }
    return std::make_unique<contracted>(make_declared(), c);
}

std::unique_ptr<vec::subject> subject_options::make_declared() const {
    if (!convention.empty() && exec.empty()) throw usage_error("--convention is for --exec subjects");
    try {
        if (!impl.empty()) return vec::make_builtin_subject(impl);
        vec::exec_options eo;
        eo.command = exec;
        eo.convention = vec::parse_convention(convention);
        eo.convention_stated = !convention.empty();
        eo.timeout_seconds = timeout;
        return vec::make_exec_subject(eo);
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    }
}

std::unique_ptr<vec::subject> subject_options::make_raw() const {
    if (exec.empty()) return nullptr;
    vec::exec_options eo;
    eo.command = exec;
    eo.convention = {"hamilton", "scalar_first", "active"};
    eo.raw_wire = true;
    eo.timeout_seconds = timeout;
    return vec::make_exec_subject(eo);
}

}  // namespace quatref::cli
