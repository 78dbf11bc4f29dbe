# tests for robots/
