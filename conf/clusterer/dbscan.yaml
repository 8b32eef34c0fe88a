# Lists by DBSCAN over edges and sizes in shares of the screen's shorter side.
defaults:
  - /schema/clusterer/dbscan@_here_
