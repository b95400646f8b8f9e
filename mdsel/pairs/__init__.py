"""Stage 2 over candidate pairs: the candidate tables (``candidates``), exact scoring of every
pair through the model (``evaluate``), closed-form pruning and batching (``fast``), and the
objective and violation helpers the stage runners share (``stage2``)."""
