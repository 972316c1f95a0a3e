/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Description
    Minimal checks for the unit test programs: each failed check prints
    what was expected and the program returns non-zero.

\*---------------------------------------------------------------------------*/

#ifndef sphTest_H
#define sphTest_H

#include "IOstreams.H"
#include <cmath>

namespace sphTest
{
    inline int& failures() { static int n = 0; return n; }
    inline int& checks() { static int n = 0; return n; }

    inline void check(bool ok, const char* what, const char* file, int line)
    {
        ++checks();
        if (!ok)
        {
            ++failures();
            Foam::Info<< "FAILED " << file << ':' << line << ": " << what << Foam::endl;
        }
    }

    inline int summary(const char* name)
    {
        Foam::Info<< name << ": " << checks() - failures() << " of " << checks()
            << " checks passed" << Foam::endl;
        return failures() ? 1 : 0;
    }
}

#define SPH_CHECK(cond) sphTest::check((cond), #cond, __FILE__, __LINE__)

#define SPH_CHECK_CLOSE(a, b, tol)                                            \
    do {                                                                      \
        const double va_ = (a), vb_ = (b);                                    \
        const bool ok_ = std::abs(va_ - vb_) <= (tol);                        \
        if (!ok_) Foam::Info<< "    " << #a << " = " << va_ << ", expected "  \
            << vb_ << " +- " << (tol) << Foam::endl;                          \
        sphTest::check(ok_, #a " close to " #b, __FILE__, __LINE__);          \
    } while (0)

#endif
