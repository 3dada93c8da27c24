/* registry.c -- the model registry: one line per model.  A new model is a
 * folder csrc/models/<model>/ that defines `const wetad_model model_<name>`
 * (schema, key tables, run; models/model.h) and one line here. */
#include "app/registry.h"

#include "models/dewet3d/dewet3d.h"
#include "models/dewetting/dewet.h"
#include "models/electro/electro.h"
#include "models/hertz/hertz.h"
#include "models/pillar/pillar.h"
#include "models/thread/thread.h"

const wetad_model *const wetad_models[] = {
    &model_hertz_axi,
    &model_dewetting_axi,
    &model_dewetting_3d,
    &model_electroadhesion,
    &model_pillar_cell,
    &model_thread,
};
const size_t wetad_models_len = sizeof wetad_models / sizeof wetad_models[0];

int wetad_registry_init(void) {
  static const case_model *schemas[sizeof wetad_models / sizeof wetad_models[0]];
  for (size_t i = 0; i < wetad_models_len; i++) schemas[i] = &wetad_models[i]->schema;
  return case_schema_init(schemas, wetad_models_len);
}
