# Monte-Carlo campaigns against the Appendix bounds: predicted bounds from certify + appendix,
# runs on oneTBB.
skateproof_layer(campaign SOURCES campaign.cpp
                 DEPS skateproof::sim skateproof::appendix skateproof::certify skateproof::io TBB::tbb)
