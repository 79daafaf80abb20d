#pragma once
// One description of every experiment field (in the spirit of Drake's Serialize(Archive*)):
// visit_experiment() walks an Experiment field by field, naming each field's key, unit,
// range and meaning, and a FieldVisitor (json/field_visitor.hpp) does one thing with it. The
// JSON reader (load.cpp), the writer of config.resolved.json (to_json) and the table in
// docs/experiment-format.md (field_docs.hpp) are three visitors of this one walk, so they cannot
// drift apart.
#include "polyform/experiment/experiment.hpp"
#include "polyform/json/field_visitor.hpp"

namespace polyform {

/// The one walk over every field of an experiment, in file order. Derived fields
/// (robots.initial_poses) are not visited; checks between fields are load_experiment's.
void visit_experiment(FieldVisitor& visitor, Experiment& e);

// The choice tables, shared with the command line, the Python module, the viewer and the
// recorder, so that each enum's names are written once.
const Choices<ModelKind>& model_choices();
const Choices<TrackingSpec::Feed>& feed_choices();
const Choices<Event::Kind>& event_choices();

}  // namespace polyform
