"""The GenEM pipeline: expressive instruction following, human-to-robot translation, code generation and feedback."""
