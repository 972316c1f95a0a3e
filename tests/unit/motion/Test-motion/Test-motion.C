/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-motion

Description
    Wall motion profiles (Function1 syntax) and their exact derivatives:
    - table: value = OpenFOAM's Function1, derivative = segment slope, 0
      outside the table (clamp) and periodic with outOfBounds repeat;
      csvFile and tableFile read from files give the same slopes
    - polynomial: value and derivative against the analytic expressions
    - sine: value = OpenFOAM's Function1; derivative = analytic
      A 2 pi f cos(2 pi f (t - t0)); with a table amplitude (a ramp) the
      product rule against a central difference of the value
    - constant: derivative 0
    - second derivatives (the wall acceleration of Adami and the probes):
      sine -A (2 pi f)^2 sin(2 pi f (t - t0)), polynomial analytic,
      constant 0; a table the three-point second difference of its knots
      on the windows between segment middles (hand-computed values, the
      bound slope jump/segment), where the old central difference of the
      velocity over 1e-6 s gives 0 between knots and 1e5 at one
    - an unsupported type (square) is a FatalIOError listing the supported

\*---------------------------------------------------------------------------*/

#include "motionProfile.H"
#include "Function1.H"
#include "IStringStream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include "sphTest.H"

using namespace Foam;

dictionary dictOf(const char* text)
{
    IStringStream is(text);
    return dictionary(is);
}


int main()
{
    const scalar twoPi = constant::mathematical::twoPi;

    // Table: piecewise linear
    {
        const dictionary d(dictOf("s table ((0 0) (1 0.1) (3 -0.1));"));
        autoPtr<motionProfile> s(motionProfile::New("s", d));
        autoPtr<Function1<scalar>> f(Function1<scalar>::New("s", d));
        for (const scalar t : {0.0, 0.3, 0.99, 1.0, 1.7, 2.999})
        {
            SPH_CHECK_CLOSE(s->value(t), f->value(t), 1e-14);
        }
        SPH_CHECK_CLOSE(s->derivative(0.5), 0.1, 1e-14);
        SPH_CHECK_CLOSE(s->derivative(1.0), -0.1, 1e-14);
        SPH_CHECK_CLOSE(s->derivative(2.5), -0.1, 1e-14);
        SPH_CHECK_CLOSE(s->derivative(3.5), 0, 1e-14);
        SPH_CHECK_CLOSE(s->derivative(-1), 0, 1e-14);

        const dictionary r
        (
            dictOf("s table ((0 0) (1 0.1) (3 -0.1)); outOfBounds repeat;")
        );
        autoPtr<motionProfile> sr(motionProfile::New("s", r));
        SPH_CHECK_CLOSE(sr->derivative(3.5), 0.1, 1e-12);
        SPH_CHECK_CLOSE(sr->derivative(5.5), -0.1, 1e-12);

        // Second derivative, by hand: slopes 0.1 on (0, 1), -0.1 on (1, 3),
        // 0 outside; segment middles 0.5 and 2, mirrored ends -0.5 and 4:
        // windows [-0.5, 0.5): 0.1/1, [0.5, 2): -0.2/1.5, [2, 4): 0.1/2
        const scalar e = 1e-6;
        const scalar oldAtKnot = (s->derivative(1 + e) - s->derivative(1 - e))/(2*e);
        Info<< "table d2s/dt2 at the knot t = 1: " << s->secondDerivative(1)
            << " (old central difference: " << oldAtKnot << ")" << endl;
        SPH_CHECK_CLOSE(s->secondDerivative(-0.2), 0.1, 1e-14);
        SPH_CHECK_CLOSE(s->secondDerivative(0.3), 0.1, 1e-14);
        SPH_CHECK_CLOSE(s->secondDerivative(1.0), -0.2/1.5, 1e-14);
        SPH_CHECK_CLOSE(s->secondDerivative(1.7), -0.2/1.5, 1e-14);
        SPH_CHECK_CLOSE(s->secondDerivative(2.5), 0.05, 1e-14);
        SPH_CHECK_CLOSE(s->secondDerivative(4.5), 0, 1e-14);
        SPH_CHECK_CLOSE(s->secondDerivative(-0.7), 0, 1e-14);

        // Bounded by the slope jump over the shorter adjacent segment, and
        // the velocity change across the table is its integral (here 0)
        scalar aMax = 0;
        scalar dv = 0;
        const label nt = 60000;
        const scalar dt = 6.0/nt;
        for (label k = 0; k < nt; ++k)
        {
            const scalar a = s->secondDerivative(-1 + (k + 0.5)*dt);
            aMax = max(aMax, mag(a));
            dv += a*dt;
        }
        Info<< "table max |d2s/dt2| " << aMax << ", integral " << dv << endl;
        SPH_CHECK(aMax <= 0.2/1 + 1e-14);
        SPH_CHECK_CLOSE(dv, 0, 1e-12);

        // Repeat: slopes wrap (period 3): middles -1, 0.5, 2, 3.5
        SPH_CHECK_CLOSE(sr->secondDerivative(0.2), 0.2/1.5, 1e-12);
        SPH_CHECK_CLOSE(sr->secondDerivative(1.0), -0.2/1.5, 1e-12);
        SPH_CHECK_CLOSE(sr->secondDerivative(2.5), 0.2/1.5, 1e-12);
        SPH_CHECK_CLOSE(sr->secondDerivative(3.2), 0.2/1.5, 1e-12);
        SPH_CHECK_CLOSE(sr->secondDerivative(-1.1), -0.2/1.5, 1e-12);
    }

    // csvFile and tableFile: the same segment slopes, read from files
    {
        const fileName csv("Test-motion-piston.csv");
        {
            OFstream os(csv);
            os << "t,s" << nl << "0,0" << nl << "1,0.1" << nl << "3,-0.1" << nl;
        }
        const fileName dat("Test-motion-piston.dat");
        {
            OFstream os(dat);
            os << "((0 0) (1 0.1) (3 -0.1))" << nl;
        }
        const dictionary dc
        (
            dictOf
            (
                "s csvFile; sCoeffs { nHeaderLine 1; refColumn 0;"
                " componentColumns (1); separator \",\"; mergeSeparators no;"
                " file \"Test-motion-piston.csv\"; }"
            )
        );
        const dictionary dt
        (
            dictOf("s tableFile; sCoeffs { file \"Test-motion-piston.dat\"; }")
        );
        for (const dictionary* d : {&dc, &dt})
        {
            autoPtr<motionProfile> s(motionProfile::New("s", *d));
            SPH_CHECK_CLOSE(s->value(2.0), 0, 1e-14);
            SPH_CHECK_CLOSE(s->derivative(0.5), 0.1, 1e-14);
            SPH_CHECK_CLOSE(s->derivative(2.5), -0.1, 1e-14);
            SPH_CHECK_CLOSE(s->derivative(3.5), 0, 1e-14);
        }
        rm(csv);
        rm(dat);
    }

    // Polynomial
    {
        const dictionary d(dictOf("s polynomial ((0.1 2) (-0.01 3) (0.5 0));"));
        autoPtr<motionProfile> s(motionProfile::New("s", d));
        for (const scalar t : {0.0, 0.5, 1.3, 2.0})
        {
            SPH_CHECK_CLOSE(s->value(t), 0.1*t*t - 0.01*t*t*t + 0.5, 1e-14);
            SPH_CHECK_CLOSE(s->derivative(t), 0.2*t - 0.03*t*t, 1e-14);
            SPH_CHECK_CLOSE(s->secondDerivative(t), 0.2 - 0.06*t, 1e-14);
        }
    }

    // Sine: v1912's own value, analytic derivative
    {
        const dictionary d
        (
            dictOf
            (
                "s sine; sCoeffs { amplitude 0.05; frequency 1.2; t0 0.2;"
                " scale 1; level 0.05; }"
            )
        );
        autoPtr<motionProfile> s(motionProfile::New("s", d));
        autoPtr<Function1<scalar>> f(Function1<scalar>::New("s", d));
        for (const scalar t : {0.0, 0.2, 0.41, 1.0, 2.3})
        {
            SPH_CHECK_CLOSE(s->value(t), f->value(t), 1e-14);
            SPH_CHECK_CLOSE
            (
                s->derivative(t),
                0.05*twoPi*1.2*Foam::cos(twoPi*1.2*(t - 0.2)), 1e-13
            );
            // -omega^2 (S/2) sin(omega (t - t0)), exactly
            SPH_CHECK_CLOSE
            (
                s->secondDerivative(t),
                -sqr(twoPi*1.2)*0.05*Foam::sin(twoPi*1.2*(t - 0.2)), 1e-13
            );
        }
        // Piston from rest: amplitude = level = S/2, t0 = T/4
        const dictionary p
        (
            dictOf
            (
                "s sine; sCoeffs { amplitude 0.04; level 0.04; frequency 1.25;"
                " t0 0.2; }"
            )
        );
        autoPtr<motionProfile> sp(motionProfile::New("s", p));
        SPH_CHECK_CLOSE(sp->value(0), 0, 1e-15);
        SPH_CHECK_CLOSE(sp->derivative(0), 0, 1e-15);
        // The largest acceleration of the stroke, (2 pi/T)^2 S/2, at t = 0
        SPH_CHECK_CLOSE(sp->secondDerivative(0), sqr(twoPi*1.25)*0.04, 1e-13);

        // Ramped amplitude: product rule against a central difference
        const dictionary r
        (
            dictOf
            (
                "s sine; sCoeffs { amplitude table ((0 0) (2 0.1));"
                " frequency 0.8; }"
            )
        );
        autoPtr<motionProfile> sr(motionProfile::New("s", r));
        const scalar e = 1e-6;
        for (const scalar t : {0.3, 0.77, 1.5})
        {
            SPH_CHECK_CLOSE
            (
                sr->derivative(t),
                (sr->value(t + e) - sr->value(t - e))/(2*e), 1e-7
            );
        }
        // Second derivative by the product rule on the table's own:
        // A = 0.05 t, A' = 0.05, A'' = 0.025 on [-1, 1), -0.025 on [1, 3)
        const scalar w = twoPi*0.8;
        for (const scalar t : {0.3, 0.77, 1.5})
        {
            const scalar A2 = t < 1 ? 0.025 : -0.025;
            SPH_CHECK_CLOSE
            (
                sr->secondDerivative(t),
                A2*Foam::sin(w*t) + 2*0.05*w*Foam::cos(w*t)
              - 0.05*t*w*w*Foam::sin(w*t),
                1e-13
            );
        }
    }

    // Constant
    {
        const dictionary d(dictOf("s 0.3;"));
        autoPtr<motionProfile> s(motionProfile::New("s", d));
        SPH_CHECK_CLOSE(s->value(1), 0.3, 1e-15);
        SPH_CHECK_CLOSE(s->derivative(1), 0, 1e-15);
        SPH_CHECK_CLOSE(s->secondDerivative(1), 0, 1e-15);
    }

    // Unsupported type
    {
        const dictionary d(dictOf("s square; sCoeffs { amplitude 1; frequency 1; }"));
        FatalIOError.throwExceptions();
        bool threw = false;
        try
        {
            motionProfile::New("s", d);
        }
        catch (const Foam::IOerror& err)
        {
            threw = true;
            const std::string msg(err.message());
            SPH_CHECK(msg.find("Unsupported Function1 type square") != std::string::npos);
            SPH_CHECK(msg.find("polynomial") != std::string::npos);
        }
        SPH_CHECK(threw);
    }

    return sphTest::summary("Test-motion");
}
