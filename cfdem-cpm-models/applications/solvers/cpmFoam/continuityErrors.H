// cpmFoam: continuity error of the volume-averaged equation,
// d(eps_f)/dt + div(eps_f u_f) = 0, after the pressure correction.
{
    const volScalarField contErr(ddtVoidfraction + fvc::div(phi));
    const scalar sumLocalContErr =
        runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();
    const scalar globalContErr =
        runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;
    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr << ", cumulative = " << cumulativeContErr << endl;
}
