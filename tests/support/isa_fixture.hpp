// A GoogleTest fixture parameterised by a batch ISA: skipped (and saying so)
// where this CPU cannot run it, otherwise selects it for the test and restores
// the previous selection afterwards.
#pragma once

#include <quatref/fast/batch.hpp>

#include <gtest/gtest.h>

namespace quatref::test {

class on_each_isa : public ::testing::TestWithParam<quatref::fast::batch::isa> {
protected:
    void SetUp() override {
        namespace b = quatref::fast::batch;
        if (!b::isa_supported(GetParam())) GTEST_SKIP() << "this CPU cannot run " << b::isa_name(GetParam());
        saved_ = b::selected_isa();
        b::select_isa(GetParam());
    }
    void TearDown() override {
        if (quatref::fast::batch::isa_supported(GetParam())) quatref::fast::batch::select_isa(saved_);
    }
    /// Whether the kernels of this ISA fuse multiply-adds.
    bool fused() const { return GetParam() != quatref::fast::batch::isa::portable; }
    quatref::fast::batch::isa saved_ = quatref::fast::batch::isa::portable;
};

}  // namespace quatref::test
