# Branch and bound over dyadic boxes (cells.hpp, forms.hpp, search.hpp) and the regular paver
# (paver.hpp): header templates, generic over the function and the test, knowing no formula of
# the paper.
skateproof_layer(bnb DEPS skateproof::scalar TBB::tbb)
