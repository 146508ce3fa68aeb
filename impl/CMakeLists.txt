# quatref::fast — the double-precision implementation. Independent of
# reference/ (no include, no shared code), no Boost.
add_library(quatref_fast STATIC src/fast.cpp)
add_library(quatref::fast ALIAS quatref_fast)
target_include_directories(quatref_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(quatref_fast PUBLIC cxx_std_20)
target_link_libraries(quatref_fast PRIVATE quatref_warnings)
