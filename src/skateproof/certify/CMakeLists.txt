# certify (on the branch and bound of bnb/), certificates, tables over grids, the paving of a
# parameter slice (map).
skateproof_layer(certify SOURCES certify.cpp certificate.cpp table.cpp paving.cpp map_cell.cpp
                 DEPS skateproof::bnb skateproof::transverse skateproof::scalar skateproof::model skateproof::io
                      TBB::tbb)
