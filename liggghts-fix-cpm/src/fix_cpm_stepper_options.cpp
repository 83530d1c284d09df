/* ----------------------------------------------------------------------
   CFD-CPM: from `fix cpm` options to a cpm-core stepper.
------------------------------------------------------------------------- */
#include "fix_cpm_stepper_options.h"

namespace cfdcpm {

cpm::StepperOptions toStepperOptions(const FixCpmOptions& o, double dt, const ParticleProperties& particles) {
  cpm::StepperOptions s;
  s.dt = dt;
  s.stressModel = o.stressModel;                 // section 6
  s.stress.epsMax = o.epsMax;
  s.stress.delta = o.delta;
  s.stress.hc.pStar = o.hcPressure;
  s.stress.hc.beta = o.hcExponent;
  s.stress.ss.fr = o.ssFr;
  s.stress.ss.r = o.ssR;
  s.stress.ss.s = o.ssS;
  s.stress.ss.epsMin = o.ssEpsMin;
  s.stress.ss.phiDeg = o.ssPhiDeg;
  s.stress.ss.particleDiameter = particles.meanDiameter;
  s.stress.lun.restitution = o.restitution;
  s.stress.lun.particleDensity = particles.meanDensity;
  s.collision.restitution = o.restitution;       // section 7
  s.collision.limiter = cpm::limiterFromName(o.limiter);
  s.collision.minMod = cpm::minModFromName(o.minMod);
  s.collision.maxViscousDiffusionNumber = o.viscousCap;
  s.collision.viscousLimit = o.viscousStickLimit ? cpm::ViscousLimit::Stick : cpm::ViscousLimit::None;
  s.collision.wallStress = o.viscousWallAdjacent ? cpm::WallFaceStress::AdjacentCell : cpm::WallFaceStress::Zero;
  s.collision.relativeReference = cpm::relativeReferenceFromName(o.relativeVelocity);
  s.collision.packing = cpm::packingCorrectionFromName(o.packing);   // section 7c
  s.dissipation.model = cpm::dissipationFromName(o.dissipation);   // section 7d
  s.dissipation.pressure = cpm::collisionalPressureFromName(o.collisionalPressure);
  s.dissipation.reference = cpm::fluctuationReferenceFromName(o.fluctuationReference);
  s.dissipation.viscosity = cpm::collisionalViscosityFromName(o.collisionalViscosity);
  s.dissipation.g0 = cpm::radialDistributionFromName(o.radialDistribution);
  s.dissipation.g0Stress = cpm::radialDistributionFromName(o.radialDistributionStress);
  s.dissipation.g0StressMax = o.g0StressMax;
  s.dissipation.restitution =
      o.restitutionEff >= 0.0 ? o.restitutionEff
                            : cpm::effectiveRestitution(o.restitution, o.friction,
                                                        cpm::frictionLawFromName(o.frictionLaw));
  s.dissipation.epsMax = o.epsMax;
  s.dissipation.particleDiameter = particles.meanDiameter;
  s.wallFriction = cpm::wallFrictionFromName(o.wallFriction);   // section 9
  s.wallPacking = o.wallFraction == "reachable" ? cpm::WallPacking::Reachable : cpm::WallPacking::Fold;   // section 4
  s.wallGradient = cpm::wallGradientFromName(o.wallGradient);   // section 7a
  s.wallReach = 0.5 * particles.meanDiameter;
  s.collision.pressurePart = o.correction == "both" || o.correction == "pressure";
  s.collision.viscousPart = o.correction == "both" || o.correction == "viscous";
  s.statisticsVelocity = o.statisticsFromFullStep ? cpm::StatisticsVelocity::FullStep : cpm::StatisticsVelocity::HalfStep;
  s.positionUpdate = o.correctedPositionUpdate ? cpm::PositionUpdate::Corrected : cpm::PositionUpdate::Verlet;
  for (int f = 0; f < NUM_WALL_FACES; ++f) {     // section 9
    s.walls[f].restitution = o.walls[f].restitution;
    s.walls[f].friction = o.walls[f].friction;
    s.walls[f].tangentialRestitution = o.walls[f].tangentialRestitution;
  }
  return s;
}

std::unique_ptr<cpm::Stepper> makeStepper(const FixCpmOptions& o, const GridBox& box, double dt,
                                          const ParticleProperties& particles, std::size_t particleCapacity) {
  const cpm::Grid grid(box.lo, box.hi, o.cells);
  return std::make_unique<cpm::Stepper>(grid, toStepperOptions(o, dt, particles), particleCapacity);
}

}  // namespace cfdcpm
