/* ----------------------------------------------------------------------
   GRANULAR-STRIBECK: the capped twins of GranularModel's tangential sub-models
   This software is distributed under the GNU General Public License.

   A twin is the stock sub-model class with calculate_forces() wrapped: mu is set to
   stribeck_mu(mu0, vc, vrel), the stock calculation runs, mu is set back to mu0.  vrel is
   GranularModel::vrel, the contact's sliding speed, computed before the tangential model
   is called, the same for a pair contact and a wall contact.
------------------------------------------------------------------------- */

#include "granular_stribeck_tangential.h"

#if GS_HAVE_GRANULAR_MODEL

#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "stribeck_friction.h"

using namespace LAMMPS_NS;
using namespace Granular_NS;
using GranularStribeck::stribeck_mu;

const char *const GranularStribeck::GRANULAR_CAPPED =
    "linear_history, mindlin, mindlin/force, mindlin_rescale, mindlin_rescale/force";

namespace {

// what every capped tangential sub-model adds: its vc and the mu of its coefficients

struct StribeckCap {
  double vc = GranularStribeck::VC_INF;
  double mu0 = 0.0;
};

// a stock tangential sub-model whose cap takes the Stribeck mu of the contact

template <class Tangential> class Capped : public Tangential, public StribeckCap {
 public:
  Capped(GranularModel *gm, LAMMPS *lmp) : Tangential(gm, lmp) {}

  void coeffs_to_local() override
  {
    Tangential::coeffs_to_local();
    mu0 = this->mu;
  }

  void calculate_forces() override
  {
    this->mu = stribeck_mu(mu0, vc, this->gm->vrel);
    Tangential::calculate_forces();
    this->mu = mu0;    // get_mu() (twisting marshall) reads mu0, as in stock
  }
};

GranSubModTangential *new_capped(const std::string &name, GranularModel *gm, LAMMPS *lmp)
{
  if (name == "linear_history") return new Capped<GranSubModTangentialLinearHistory>(gm, lmp);
  if (name == "mindlin") return new Capped<GranSubModTangentialMindlin>(gm, lmp);
  if (name == "mindlin/force") return new Capped<GranSubModTangentialMindlinForce>(gm, lmp);
  if (name == "mindlin_rescale") return new Capped<GranSubModTangentialMindlinRescale>(gm, lmp);
  if (name == "mindlin_rescale/force")
    return new Capped<GranSubModTangentialMindlinRescaleForce>(gm, lmp);
  // the classic wall models (define_classic_model): hooke/history, hertz/history
  if (name == "linear_history_classic")
    return new Capped<GranSubModTangentialLinearHistoryClassic>(gm, lmp);
  if (name == "mindlin_classic") return new Capped<GranSubModTangentialMindlinClassic>(gm, lmp);
  return nullptr;
}

StribeckCap *cap_of(GranularModel *model)
{
  return dynamic_cast<StribeckCap *>(model->tangential_model);
}

}    // namespace

/* ---------------------------------------------------------------------- */

bool GranularStribeck::granular_capped(const std::string &name)
{
  return name == "linear_history" || name == "mindlin" || name == "mindlin/force" ||
      name == "mindlin_rescale" || name == "mindlin_rescale/force";
}

bool GranularStribeck::is_capped(GranularModel *model)
{
  return cap_of(model) != nullptr;
}

double GranularStribeck::vc_of(GranularModel *model)
{
  StribeckCap *cap = cap_of(model);
  return cap ? cap->vc : VC_INF;
}

/* ----------------------------------------------------------------------
   the twin takes the stock sub-model's name, coefficients, history and svector slots; its
   init() is called as GranularModel::init() called the stock one's
------------------------------------------------------------------------- */

bool GranularStribeck::cap_tangential(LAMMPS *lmp, GranularModel *model, double vc)
{
  GranSubModTangential *stock = model->tangential_model;
  if (StribeckCap *cap = cap_of(model)) {
    cap->vc = vc;
    return true;
  }
  GranSubModTangential *capped = new_capped(stock->name, model, lmp);
  if (!capped) return false;

  capped->name = stock->name;
  capped->allocate_coeffs();
  for (int k = 0; k < stock->num_coeffs; k++) capped->coeffs[k] = stock->coeffs[k];
  capped->coeffs_to_local();
  capped->history_index = stock->history_index;
  capped->index_svector = stock->index_svector;
  capped->init();
  dynamic_cast<StribeckCap *>(capped)->vc = vc;

  model->sub_models[TANGENTIAL] = capped;
  model->tangential_model = capped;
  delete stock;
  return true;
}

#endif    // GS_HAVE_GRANULAR_MODEL
