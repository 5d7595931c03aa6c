// The particle species of the cascade (sim/cascade.h): PDG codes, masses, charges.
#include "sim/cascade.h"

#include "sim/materials.h"

namespace sdhcal::sim {

int Pdg(Species s) {
  switch (s) {
    case Species::kPiPlus:
      return 211;
    case Species::kPiMinus:
      return -211;
    case Species::kPi0:
      return 111;
    case Species::kProton:
      return 2212;
    case Species::kNeutron:
      return 2112;
    case Species::kPhoton:
      return 22;
    case Species::kElectron:
      return 11;
    case Species::kMuMinus:
      return 13;
    case Species::kMuPlus:
      return -13;
  }
  return 0;
}

double Mass(Species s) {
  switch (s) {
    case Species::kPiPlus:
    case Species::kPiMinus:
      return kPionMass;
    case Species::kPi0:
      return kPi0Mass;
    case Species::kProton:
      return kProtonMass;
    case Species::kNeutron:
      return kNeutronMass;
    case Species::kPhoton:
      return 0.0;
    case Species::kElectron:
      return kElectronMass;
    case Species::kMuMinus:
    case Species::kMuPlus:
      return kMuonMass;
  }
  return 0.0;
}

int Charge(Species s) {
  switch (s) {
    case Species::kPiPlus:
    case Species::kProton:
    case Species::kMuPlus:
      return 1;
    case Species::kPiMinus:
    case Species::kElectron:
    case Species::kMuMinus:
      return -1;
    default:
      return 0;
  }
}

}  // namespace sdhcal::sim
