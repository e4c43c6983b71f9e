#pragma once
// traction::Vec2 as a Python (x, y) tuple of floats, metres or m/s as the
// field says; any sequence of two numbers converts back.
#include <pybind11/pybind11.h>

#include "traction/vec2.hpp"

namespace pybind11::detail {

template <>
struct type_caster<traction::Vec2> {
    PYBIND11_TYPE_CASTER(traction::Vec2, const_name("tuple[float, float]"));

    bool load(handle src, bool /*convert*/) {
        if (!src || !PySequence_Check(src.ptr()) || PyUnicode_Check(src.ptr())) return false;
        const auto seq = reinterpret_borrow<sequence>(src);
        if (seq.size() != 2) return false;
        try {
            value.x = seq[0].cast<double>();
            value.y = seq[1].cast<double>();
        } catch (const cast_error&) {
            return false;
        }
        return true;
    }

    static handle cast(const traction::Vec2& v, return_value_policy /*policy*/, handle /*parent*/) {
        return make_tuple(v.x, v.y).release();
    }
};

}  // namespace pybind11::detail
