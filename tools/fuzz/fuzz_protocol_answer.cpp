// libFuzzer harness: the protocol's answer and greeting readers
// (exec_subject.hpp: parse_answer, parse_hello). The first byte picks the
// operation and the storage order; the rest is one answer line. Any line is
// read as ok (with exactly the operation's outputs, each of its kind's size),
// error, unsupported, or broken with a message that starts "garbage answer";
// never an exception, never a crash.
#include <quatref/vectors/catalogue.hpp>
#include <quatref/vectors/exec_subject.hpp>

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1 || size > (1u << 16)) return 0;
    namespace vec = quatref::vec;
    const auto& ops = vec::operations();
    const vec::operation_info& op = ops[data[0] % ops.size()];
    const std::string storage = data[0] & 0x80 ? "scalar_last" : "scalar_first";
    const std::string line(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        const vec::call_result r = vec::parse_answer(op, storage, line);
        if (r.st == vec::call_result::status::ok) {
            if (r.outputs.size() != op.outputs.size()) std::abort();
            for (std::size_t i = 0; i < r.outputs.size(); ++i)
                if (r.outputs[i].size() != vec::size_of(op.outputs[i].second)) std::abort();
        } else if (r.st == vec::call_result::status::broken) {
            if (r.message.rfind("garbage answer", 0) != 0) std::abort();
        }
        std::string name, version, convention;
        if (vec::parse_hello(line, name, version, convention) && name.empty()) std::abort();
    } catch (...) {
        std::abort();  // the reader must not throw: a bad answer is a result
    }
    return 0;
}
