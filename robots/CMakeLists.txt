# robots layer
