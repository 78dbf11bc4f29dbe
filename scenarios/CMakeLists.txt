# scenarios layer
