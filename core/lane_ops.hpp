// The scalar lane type: doubles and bools under the names of Google Highway's
// vector and mask operations, so that one formula written with Add, Mul,
// IfThenElse, ... compiles both for a plain double (energy, stiffness,
// impulses) and for a register of robots or springs (core/lane_kernel-inl.h,
// where argument-dependent lookup finds Highway's overloads). Each is the one
// IEEE operation its name says, correctly rounded, so a formula gives the same
// bits in every lane of every width.
#pragma once

#include <cmath>

namespace springbok {

inline double Add(double a, double b) { return a + b; }
inline double Sub(double a, double b) { return a - b; }
inline double Mul(double a, double b) { return a * b; }
inline double Div(double a, double b) { return a / b; }
inline double Neg(double a) { return -a; }
inline double Sqrt(double a) { return std::sqrt(a); }

inline bool Eq(double a, double b) { return a == b; }
inline bool Ne(double a, double b) { return a != b; }
inline bool Lt(double a, double b) { return a < b; }
inline bool Le(double a, double b) { return a <= b; }
inline bool Gt(double a, double b) { return a > b; }

inline bool And(bool a, bool b) { return a && b; }
inline bool Or(bool a, bool b) { return a || b; }
inline bool AndNot(bool not_a, bool b) { return !not_a && b; }

inline double IfThenElse(bool mask, double yes, double no) { return mask ? yes : no; }

// Whether the mask holds anywhere; `like` names the lane type (core/lane_kernel-inl.h
// has the overload for registers).
inline bool AnyTrue(double /*like*/, bool mask) { return mask; }
inline double IfThenZeroElse(bool mask, double no) { return mask ? 0.0 : no; }
inline double IfThenElseZero(bool mask, double yes) { return mask ? yes : 0.0; }

}  // namespace springbok
