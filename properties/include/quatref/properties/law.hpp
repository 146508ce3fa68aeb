// quatref properties — a law: a named property over an implementation (Ops,
// see ops.hpp), with the operations it needs and its relative cost.
#pragma once

#include <string>
#include <vector>

namespace quatref::prop {

struct law_info {
    std::string name;   ///< e.g. "product_associative"
    std::string group;  ///< algebra, rotation, double_cover, shepperd, error_quaternion, kinematics
    std::vector<std::string> needs;  ///< catalogue operations it calls
    int cost = 1;                    ///< test cases are divided by this (expensive laws run fewer)
    std::string statement;           ///< the law and its tolerance, in words
    bool reference_only = false;     ///< relates operations only the reference has (both products)
};

template <class Ops>
struct law : law_info {
    void (*body)(const Ops&);
};

template <class Ops>
law<Ops> make_law(std::string name, std::string group, std::vector<std::string> needs, int cost, std::string statement,
                  void (*body)(const Ops&)) {
    law<Ops> l;
    l.name = std::move(name), l.group = std::move(group), l.needs = std::move(needs), l.cost = cost;
    l.statement = std::move(statement), l.body = body;
    return l;
}

}  // namespace quatref::prop
