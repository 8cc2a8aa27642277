# The claims ledger (`apibrm check claims`): one row per thesis claim, judged on the theory checks
# and on the experiments' recorded results; above experiments/, whose results it judges.
add_library(apibrm_claims STATIC
  ledger.cc
  tuned.cc
  recorded.cc
  bellman_gram_spectra.cc
  thm_2_1.cc
  eq_3_26.cc
  thm_3_2.cc
  eq_3_39.cc
  table_3_1.cc
  incremental_batch.cc
  thm_4_3.cc
  thm_4_2.cc
  eq_4_17_4_20.cc
  sparsity.cc
  chapter5.cc
  comparisons.cc
  reading_study.cc)
add_library(apibrm::claims ALIAS apibrm_claims)
target_link_libraries(apibrm_claims PUBLIC apibrm::experiments PRIVATE apibrm_warnings)
