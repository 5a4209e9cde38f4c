# The certified search for eps (docs/design.md): the spec, the search and its front.
skateproof_layer(design
  SOURCES spec.cpp search.cpp outputs.cpp
  DEPS skateproof::appendix skateproof::certify skateproof::control skateproof::model
       skateproof::io TBB::tbb)
