# JSON Schema of the Snakefile's config (--config KEY=VALUE; study/workflow.md), checked
# with snakemake.utils.validate before anything is read
$schema: "http://json-schema.org/draft-07/schema#"
type: object
additionalProperties: false
properties:
  campaign: {type: string, description: "campaign names or folders, space separated"}
  build: {type: string, description: "the build folder of lmp and the plugin"}
  work: {type: string, description: "the work folder of the one campaign named"}
  dt: {type: number, exclusiveMinimum: 0, description: "timestep (s) of the cost"}
  us: {type: number, exclusiveMinimum: 0, description: "microseconds per atom-step of the cost"}
  commit: {enum: ["yes", "no", true, false], description: "commit rows and checkpoints in batches"}
  commit_every: {type: number, exclusiveMinimum: 0, description: "seconds between two batches"}
