# tools layer
