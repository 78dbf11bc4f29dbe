# tests for scenarios/
