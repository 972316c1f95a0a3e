/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "wallMotion.H"
#include "sphCheck.H"

Foam::wallMotion::wallMotion
(
    const fvMesh& mesh,
    const dictionary& wallsDict
)
:
    motionOf_(mesh.boundaryMesh().size(), -1)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const wordList walls(wallsDict.get<wordList>("patches"));
    const dictionary& motionDict = wallsDict.subDict("motion");
    const Vector<label>& sol = mesh.solutionD();

    for (const entry& e : motionDict)
    {
        const word& name = e.keyword();
        if (!e.isDict())
        {
            FatalIOErrorInFunction(motionDict)
                << "Entry " << name << " of " << motionDict.name()
                << " is not a dictionary" << nl
                << "    e.g. " << name << " { direction (1 0 0);"
                << " displacement table ((0 0) (1 0.1)); }"
                << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        if (!walls.found(name))
        {
            FatalIOErrorInFunction(motionDict)
                << "Moving patch " << name << " in " << motionDict.name()
                << " is not in walls.patches " << walls
                << exit(FatalIOError);
        }

        vector dir(d.get<vector>("direction"));
        for (direction c = 0; c < 3; ++c)
        {
            if (sol[c] < 0 && mag(dir[c]) > SMALL)
            {
                FatalIOErrorInFunction(d)
                    << "Invalid direction " << dir << " in " << d.name()
                    << ": it has a component along the empty direction "
                    << label(c) << " of the 2D mesh" << nl
                    << "    allowed: a non-zero vector in the plane of the"
                    << " case" << exit(FatalIOError);
            }
        }
        if (mag(dir) < SMALL)
        {
            FatalIOErrorInFunction(d)
                << "Invalid direction " << dir << " in " << d.name()
                << nl << "    allowed range: |direction| > 0"
                << exit(FatalIOError);
        }
        dir /= mag(dir);

        const label patchi = pbm.findPatchID(name);
        motionOf_[patchi] = patchIds_.size();
        patchIds_.append(patchi);
        names_.append(name);
        direction_.append(dir);
        displacement_.append(motionProfile::New("displacement", d));
        applied_.append(0);

        Info<< "wallMotion: patch " << name << " moves along " << dir
            << ", displacement " << displacement_.last().type()
            << ", s(0) = " << displacement_.last().value(0)
            << ", ds/dt(0) = " << displacement_.last().derivative(0) << endl;
    }
}


Foam::autoPtr<Foam::wallMotion> Foam::wallMotion::New
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    if (!dict.found("walls") || !dict.subDict("walls").found("motion"))
    {
        return nullptr;
    }
    return autoPtr<wallMotion>(new wallMotion(mesh, dict.subDict("walls")));
}


void Foam::wallMotion::initialise
(
    sphParticles& P,
    const scalar t,
    const bool atRest
)
{
    label nMoving = 0;
    forAll(P.kind, i)
    {
        if (P.kind[i] != sphParticles::FLUID && motionIndex(P.patch[i]) >= 0)
        {
            P.kind[i] = sphParticles::MOVING_WALL;
            ++nMoving;
        }
        else if (P.kind[i] == sphParticles::MOVING_WALL)
        {
            // A patch no longer moving on restart: fixed from here on
            P.kind[i] = sphParticles::WALL;
        }
    }
    forAll(applied_, m)
    {
        applied_[m] = atRest ? 0 : displacement_[m].value(t);
    }
    move(P, t);
    Info<< "wallMotion: " << nMoving << " moving wall particles at t = "
        << t << endl;
}


void Foam::wallMotion::move(sphParticles& P, const scalar t)
{
    const label nm = size();
    List<vector> shift(nm), vel(nm);
    forAll(shift, m)
    {
        const scalar s = displacement_[m].value(t);
        shift[m] = (s - applied_[m])*direction_[m];
        vel[m] = displacement_[m].derivative(t)*direction_[m];
        applied_[m] = s;
    }

    const label n = P.size();
    const label* kind = P.kind.cdata();
    const label* patch = P.patch.cdata();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] == sphParticles::MOVING_WALL)
        {
            const label m = motionOf_[patch[i]];
            P.x[i] += shift[m];
            P.U[i] = vel[m];
        }
    }
}
