// The process side of tools/PROTOCOL.md: fork/exec with two pipes, one
// request line out, one answer line back, a deadline per answer. A subject
// that dies, hangs or answers garbage is killed, the failure is reported for
// that test (status broken), and a fresh process serves the next test.
#include <quatref/vectors/exec_subject.hpp>

#include <quatref/vectors/numbers.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <chrono>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace quatref::vec {

namespace {

class exec_subject final : public subject {
public:
    explicit exec_subject(exec_options opt) : opt_(std::move(opt)) {
        std::signal(SIGPIPE, SIG_IGN);  // a dead subject must be an answer, not our death
        start();
    }
    ~exec_subject() override { stop(true); }

    std::string name() const override { return name_; }
    std::string version() const override { return version_; }
    convention_spec convention() const override { return opt_.convention; }
    contract_spec contract() const override { return contract_; }

    call_result call(const std::string& op, const values& in) override {
        if (pid_ < 0) {
            if (restarts_ >= opt_.max_restarts)
                return {call_result::status::broken, {}, "given up after " + std::to_string(restarts_) + " restarts"};
            ++restarts_;
            try {
                start();
            } catch (const std::exception& e) {
                return {call_result::status::broken, {}, std::string("restart failed: ") + e.what()};
            }
        }
        const operation_info& info = operation(op);
        std::string line = op;
        for (std::size_t i = 0; i < in.size(); ++i) {
            const std::vector<double> v = info.inputs[i].second == kind::quat ? to_storage(opt_.convention.storage, in[i]) : in[i];
            for (double x : v) line += " " + format_hex(x);
        }
        std::string answer, why;
        if (!send(line + "\n", why) || !receive(answer, why)) {
            stop(false);
            return {call_result::status::broken, {}, why};
        }
        call_result r = parse_answer(info, opt_.convention.storage, answer);
        if (r.st == call_result::status::broken) stop(false);  // garbage: the subject is restarted
        return r;
    }

private:
    void start() {
        int to_child[2], from_child[2];
        if (pipe2(to_child, O_CLOEXEC) != 0 || pipe2(from_child, O_CLOEXEC) != 0)
            throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
        const pid_t pid = fork();
        if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
        if (pid == 0) {
            setpgid(0, 0);  // its own process group: a kill reaches whatever the shell started
            dup2(to_child[0], 0);
            dup2(from_child[1], 1);
            execl("/bin/sh", "sh", "-c", opt_.command.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        setpgid(pid, pid);  // also from this side, so that it holds before either runs on
        close(to_child[0]);
        close(from_child[1]);
        pid_ = pid;
        in_ = to_child[1];
        out_ = from_child[0];
        buffer_.clear();
        std::string hello, why;
        if (!send("quatref-protocol 1\n", why) || !receive(hello, why)) {
            stop(false);
            throw std::runtime_error("subject '" + opt_.command + "' did not greet: " + why);
        }
        std::string greeted;
        if (!parse_hello(hello, name_, version_, greeted)) {
            stop(false);
            throw std::runtime_error("subject '" + opt_.command + "' greeted with \"" + hello.substr(0, 80) +
                                     "\", expected \"hello NAME VERSION\"");
        }
        if (const std::string c = take_greeting_word(version_, "contract="); !c.empty()) {
            try {
                contract_ = parse_contract(c);
            } catch (const std::invalid_argument& e) {
                stop(false);
                throw std::runtime_error("subject '" + opt_.command + "' greets with contract=" + c + ": " + e.what());
            }
        }
        if (!greeted.empty() && !opt_.raw_wire) {
            convention_spec g;
            try {
                g = parse_convention(greeted);
            } catch (const std::invalid_argument& e) {
                stop(false);
                throw std::runtime_error("subject '" + opt_.command + "' greets with convention=" + greeted + ": " + e.what());
            }
            if (opt_.convention_stated && !(g == opt_.convention)) {
                stop(false);
                throw std::runtime_error("subject '" + opt_.command + "' declares convention " + g.str() +
                                         " in its greeting, but --convention says " + opt_.convention.str());
            }
            opt_.convention = g;  // and a restarted subject must say the same
            opt_.convention_stated = true;
        }
    }

    void stop(bool polite) {
        if (pid_ < 0) return;
        if (polite) {
            std::string why;
            send("quit\n", why);
        }
        close(in_);
        close(out_);
        // Give a polite subject a moment to exit on quit or EOF, then kill it.
        int status = 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(polite ? 500 : 0);
        while (waitpid(pid_, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() >= deadline) {
                kill(-pid_, SIGKILL);
                waitpid(pid_, &status, 0);
                break;
            }
            usleep(5000);
        }
        kill(-pid_, SIGKILL);  // the group: a child the shell forked must not outlive its subject
        pid_ = -1;
    }

    bool send(const std::string& s, std::string& why) {
        std::size_t off = 0;
        while (off < s.size()) {
            const ssize_t n = write(in_, s.data() + off, s.size() - off);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                why = "subject crashed (its input is closed)";
                return false;
            }
            off += static_cast<std::size_t>(n);
        }
        return true;
    }

    bool receive(std::string& line, std::string& why) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(opt_.timeout_seconds);
        for (;;) {
            const auto nl = buffer_.find('\n');
            if (nl != std::string::npos) {
                line = buffer_.substr(0, nl);
                if (!line.empty() && line.back() == '\r') line.pop_back();
                buffer_.erase(0, nl + 1);
                return true;
            }
            if (buffer_.size() > (1u << 20)) {
                why = "garbage answer: a line longer than 1 MiB";
                return false;
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) {
                why = "subject hung (no answer within " + std::to_string(opt_.timeout_seconds) + " s)";
                return false;
            }
            pollfd p{out_, POLLIN, 0};
            const int r = poll(&p, 1, static_cast<int>(left.count()));
            if (r < 0 && errno == EINTR) continue;
            if (r == 0) continue;
            char buf[4096];
            const ssize_t n = read(out_, buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                int status = 0;
                const pid_t w = waitpid(pid_, &status, WNOHANG);
                why = "subject crashed";
                if (w == pid_ && WIFSIGNALED(status)) why += " (signal " + std::to_string(WTERMSIG(status)) + ")";
                else if (w == pid_ && WIFEXITED(status)) why += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
                return false;
            }
            buffer_.append(buf, static_cast<std::size_t>(n));
        }
    }

    exec_options opt_;
    pid_t pid_ = -1;
    int in_ = -1, out_ = -1;
    std::string buffer_, name_, version_;
    contract_spec contract_;  ///< from the greeting (contract=SPEC), else any input
    int restarts_ = 0;
};

}  // namespace

std::unique_ptr<subject> make_exec_subject(const exec_options& opt) { return std::make_unique<exec_subject>(opt); }

call_result parse_answer(const operation_info& info, const std::string& storage, const std::string& answer) {
    if (answer == "unsupported") return {call_result::status::unsupported, {}, {}};
    if (answer.rfind("error", 0) == 0 && (answer.size() == 5 || answer[5] == ' '))
        return {call_result::status::error, {}, answer.size() > 6 ? answer.substr(6) : "error"};
    if (answer.rfind("ok", 0) != 0 || (answer.size() != 2 && answer[2] != ' '))
        return {call_result::status::broken, {}, "garbage answer: \"" + answer.substr(0, 80) + "\""};
    std::istringstream is(answer.substr(2));
    std::vector<double> nums;
    std::string tok;
    std::size_t need = 0;
    for (const auto& o : info.outputs) need += size_of(o.second);
    try {
        // (at most need + 1 numbers are read: an enormous answer is refused as soon as it is too long)
        while (nums.size() <= need && is >> tok) nums.push_back(parse_hex(tok));
    } catch (const std::invalid_argument& e) {
        return {call_result::status::broken, {}, std::string("garbage answer: ") + e.what()};
    }
    if (nums.size() != need)
        return {call_result::status::broken, {},
                "garbage answer: " + std::string(nums.size() > need ? "more than " + std::to_string(need) : std::to_string(nums.size())) +
                    " numbers, " + info.name + " has " + std::to_string(need)};
    values out;
    std::size_t k = 0;
    for (const auto& o : info.outputs) {
        std::vector<double> v(nums.begin() + static_cast<long>(k), nums.begin() + static_cast<long>(k + size_of(o.second)));
        k += size_of(o.second);
        out.push_back(o.second == kind::quat ? from_storage(storage, v) : v);
    }
    return {call_result::status::ok, std::move(out), {}};
}

std::string take_greeting_word(std::string& version, const std::string& key) {
    // The version is free-form; only a whole word KEY=VALUE is taken out.
    std::istringstream words(version);
    std::string w, rest, value;
    bool found = false;
    while (words >> w) {
        if (!found && w.rfind(key, 0) == 0) {
            value = w.substr(key.size());
            found = true;
            continue;
        }
        rest += (rest.empty() ? "" : " ") + w;
    }
    if (found) version = rest;  // else untouched, spacing included
    return value;
}

bool parse_hello(const std::string& line, std::string& name, std::string& version, std::string& convention) {
    std::istringstream is(line);
    std::string word;
    name.clear(), version.clear();
    is >> word >> name;
    std::getline(is >> std::ws, version);
    convention = take_greeting_word(version, "convention=");
    return word == "hello" && !name.empty();
}

convention_spec parse_convention(const std::string& spec) {
    convention_spec c;
    std::string word;
    auto take = [&](const std::string& w) {
        if (w.empty()) return;
        if (w == "hamilton" || w == "shuster") c.product = w;
        else if (w == "active" || w == "passive") c.sense = w;
        else if (w == "scalar_first" || w == "scalar_last") c.storage = w;
        else if (w == "binary64" || w == "binary32") c.precision = w;
        else throw std::invalid_argument("unknown convention word '" + w +
                                         "' (want hamilton|shuster, active|passive, scalar_first|scalar_last, binary64|binary32)");
    };
    for (char ch : spec) {
        if (ch == ',' || ch == '/' || ch == ' ') take(word), word.clear();
        else word += ch;
    }
    take(word);
    return c;
}

}  // namespace quatref::vec
