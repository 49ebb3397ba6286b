# JSON Schema of a campaign definition, study/campaigns/NAME/campaign.yaml (study/workflow.md).
# Every scalar is read as text (YAML's BaseLoader): numbers keep the spelling of the
# definition, which names the runs and packings (0.60 -> phi0.6, 6e-5 stays 6e-5). Each
# pattern's "message" is what stribeck_study/campaign.py says when a value does not match;
# the numeric bounds it says are checked there too.
$schema: "http://json-schema.org/draft-07/schema#"
title: campaign definition
type: object
definitions:
  number: {type: string, pattern: "^[+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?$", message: "must be a number"}
  phi_item:
    type: string
    pattern: "^([+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?|[^:]*:[^:]*:[^:]*)$"
    message: "is not a number nor a range A:B:STEP"
  phi_list: {type: array, minItems: 1, items: {$ref: "#/definitions/phi_item"}, message: "empty phi list"}
required: [scene, phi, seeds, U, strain_transient, strain_sample, materials]
additionalProperties: false
properties:
  scene: {type: string, enum: [quick, paper]}
  phi: {$ref: "#/definitions/phi_list"}
  seeds:
    type: array
    minItems: 1
    items: {type: string, pattern: "^[1-9][0-9]*$", message: "must be a whole number >= 1"}
  U: {type: array, minItems: 1, items: {$ref: "#/definitions/number"}}
  strain_transient: {$ref: "#/definitions/number"}
  strain_sample: {$ref: "#/definitions/number"}
  prep: {type: string, enum: [frictionless, own]}
  keep: {type: string, enum: [none, series]}
  restart_every: {$ref: "#/definitions/number"}
  vars: {type: string, description: "further in.shear -var arguments, as written"}
  order: {type: string, description: "a file beside campaign.yaml: run names, one a line, run first in that order"}
  materials:
    type: object
    minProperties: 1
    message: "no material (materials: NAME: {model: ch|sh, mu0: X, ...})"
    propertyNames: {pattern: "^[A-Za-z0-9.+-]+$", message: "letters, digits, . + - only"}
    additionalProperties:
      type: object
      required: [model, mu0]
      additionalProperties: false
      properties:
        model: {type: string, enum: [ch, sh]}
        mu0: {$ref: "#/definitions/number"}
        Vc: {type: string, pattern: "^(inf|[+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?)$", message: "must be a number >= 0 or inf"}
        Kn: {$ref: "#/definitions/number"}
        kt: {$ref: "#/definitions/number"}
        gamman: {$ref: "#/definitions/number"}
        phi: {$ref: "#/definitions/phi_list"}
