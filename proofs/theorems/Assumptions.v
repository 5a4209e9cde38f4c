(* The axioms the main theorems of Region.v and Symmetry.v rest on. The CTest test
   coq_theorems_assumptions checks that this prints only the axioms of Coq's standard real
   numbers. *)
From SkateproofTheorems Require Import Region Symmetry.

Print Assumptions transverse_iff_region.
Print Assumptions transverse_all_eta_iff_region.
Print Assumptions det_Hg_bar_sign.
Print Assumptions region_inf_det_pos.
Print Assumptions cond38_region.
Print Assumptions cond38_not_necessary.
Print Assumptions paper_set_transverse.
Print Assumptions sign_mirror_Hg_bar.
Print Assumptions sign_mirror_det.
Print Assumptions mu0_mirror_Hg_bar.
Print Assumptions mu0_mirror_det.
