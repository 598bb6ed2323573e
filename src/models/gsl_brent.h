#pragma once
// GSL's one-dimensional solvers driven by any C++ callable: the gsl_function wrapper and Brent's
// bracketing root finder, shared by the fit of C and the shooting solver.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>

namespace knudsen::models {

// A gsl_function calling f(x); f must outlive it.
template <class F>
gsl_function gsl_callback(F& f) {
  return {[](double x, void* params) { return (*static_cast<F*>(params))(x); }, &f};
}

struct BrentRoot {
  double root = 0, lo = 0, hi = 0;  // the last estimate and bracket
  int iterations = 0;
};

// Brent's method on f over [lo, hi] (f(lo) and f(hi) of opposite signs) until the bracket is
// within abs + rel |x| or after max_iterations.
template <class F>
BrentRoot brent_root(F& f, double lo, double hi, double abs, double rel, int max_iterations) {
  gsl_function fn = gsl_callback(f);
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(solver, &fn, lo, hi);
  BrentRoot r{hi, lo, hi, 0};
  while (r.iterations < max_iterations) {
    ++r.iterations;
    gsl_root_fsolver_iterate(solver);
    r.root = gsl_root_fsolver_root(solver);
    r.lo = gsl_root_fsolver_x_lower(solver);
    r.hi = gsl_root_fsolver_x_upper(solver);
    if (gsl_root_test_interval(r.lo, r.hi, abs, rel) != GSL_CONTINUE) break;
  }
  gsl_root_fsolver_free(solver);
  return r;
}

}  // namespace knudsen::models
