(* Morin & Samson, IEEE TAC 2018, (35)-(37) and (18)-(19): the two symmetries the certifier
   uses for the Appendix suprema (src/skateproof/transverse/symmetry.hpp), for every e1..e4,
   mu, alpha and eta_bar, on the definitions of Skateproof.v.

   S: (a1, a2, eta) |-> (PI - a1, a2, -eta) carries the case (-e1, e2, -e3, e4, mu) onto
      (e1, e2, e3, e4, mu):  f_g = (f1, f2, f3) changes to (-f1, -f2, f3), x4* to -x4*, and
      H_g_bar(S x) = diag(1, 1, -1) H_g_bar(x) diag(1, 1, -1)          (sign_mirror_Hg_bar);
   M: (a1, a2, eta) |-> (PI + a1, -a2, -eta) carries mu = 0 onto itself, with the same
      changes of f_g and x4*, and
      H_g_bar(M x) = diag(1, 1, -1) H_g_bar(x) diag(1, -1, 1)          (mu0_mirror_Hg_bar).
   H_g_bar's entries are those of det_Hg_bar in Skateproof.v: column 1 (cos f3, sin f3, x4_star),
   columns 2-3 minus the alpha-derivatives D1fi, D2fi (proven there to be the derivatives).
   The sign matrices are orthogonal, so |f_g|, |x4*|, det H_g_bar (also proven here), and the
   norms of H_g_bar^-1 agree at the two points. Since the identity of f = Psi(f_c, eta) holds
   for every eta, its eta-derivative (d f_g / d eta_bar, the Appendix's D) changes by the same
   signs times -1; that last step is the chain rule and is not restated here. *)
Require Import Reals Lra.
From Skateproof Require Import Skateproof.
Open Scope R_scope.

Lemma sin_S a : sin (PI - a) = sin a.
Proof. apply sin_PI_x. Qed.
Lemma cos_S a : cos (PI - a) = - cos a.
Proof. rewrite cos_minus, cos_PI, sin_PI. ring. Qed.
Lemma sin2_S a : sin (2 * (PI - a)) = - sin (2 * a).
Proof. rewrite !sin_2a, sin_S, cos_S. ring. Qed.
Lemma cos2_S a : cos (2 * (PI - a)) = cos (2 * a).
Proof. rewrite !cos_2a, sin_S, cos_S. ring. Qed.
Lemma sin_M a : sin (PI + a) = - sin a.
Proof. rewrite Rplus_comm. apply neg_sin. Qed.
Lemma cos_M a : cos (PI + a) = - cos a.
Proof. rewrite Rplus_comm. apply neg_cos. Qed.
Lemma sin2_M a : sin (2 * (PI + a)) = sin (2 * a).
Proof. rewrite !sin_2a, sin_M, cos_M. ring. Qed.
Lemma cos2_M a : cos (2 * (PI + a)) = cos (2 * a).
Proof. rewrite !cos_2a, sin_M, cos_M. ring. Qed.
Lemma sin2_N a : sin (2 * - a) = - sin (2 * a).
Proof. rewrite !sin_2a, sin_neg, cos_neg. ring. Qed.
Lemma cos2_N a : cos (2 * - a) = cos (2 * a).
Proof. rewrite !cos_2a, sin_neg, cos_neg. ring. Qed.

Ltac trig :=
  rewrite ?sin2_S, ?cos2_S, ?sin2_M, ?cos2_M, ?sin2_N, ?cos2_N, ?sin_S, ?cos_S, ?sin_M, ?cos_M,
    ?sin_neg, ?cos_neg.
(* Unfold the definitions of Skateproof.v down to sin, cos, atan and Rpower. *)
Ltac defs :=
  unfold det_Hg_bar, det3, x4_star, f1, f2, f3, f4, Psi1, Psi2, Psi3, Psi4, w,
    D1f1, D2f1, D1f2, D2f2, D1f3, D2f3, fc1, fc2, fc3, fc4.

Section Symmetries.
Variables e1 e2 e3 e4 mu : R.

(* --- S: case (-e1, e2, -e3, e4, mu) at x, case (e1, e2, e3, e4, mu) at S x. --- *)

Lemma w_S a1 a2 eta :
  w e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = w (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof. unfold w, fc1, fc3. trig. field. Qed.

Lemma f1_S a1 a2 eta :
  f1 e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = - f1 (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof. unfold f1, Psi1, fc1. trig. field. Qed.
Lemma f2_S a1 a2 eta :
  f2 e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = - f2 (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof. unfold f2, Psi2, fc1, fc4. trig. field. Qed.
Lemma f3_S a1 a2 eta :
  f3 e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = f3 (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof. unfold f3, Psi3. f_equal. unfold fc1, fc3. trig. field. Qed.
Lemma x4_S a1 a2 eta :
  x4_star e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = - x4_star (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof.
  unfold x4_star, f4, Psi4.
  replace (fc3 e1 e2 e4 (PI - a1) a2 + - eta * fc1 e1 e3 mu (PI - a1) a2)
    with (fc3 (- e1) e2 e4 a1 a2 + eta * fc1 (- e1) (- e3) mu a1 a2)
    by (unfold fc1, fc3; trig; field).
  unfold fc2. trig. unfold Rdiv. ring.
Qed.

Lemma D1f1_S a1 a2 eta : D1f1 e1 (PI - a1) a2 (- eta) = D1f1 (- e1) a1 a2 eta.
Proof. unfold D1f1. trig. field. Qed.
Lemma D2f1_S a1 a2 eta : D2f1 e3 (PI - a1) a2 (- eta) = - D2f1 (- e3) a1 a2 eta.
Proof. unfold D2f1. field. Qed.
Lemma D1f2_S a1 a2 eta :
  D1f2 e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = D1f2 (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof. unfold D1f2, fc1. trig. field. Qed.
Lemma D2f2_S a1 a2 eta :
  D2f2 e1 e3 e4 mu (PI - a1) a2 (- eta) = - D2f2 (- e1) (- e3) e4 mu a1 a2 eta.
Proof. unfold D2f2, fc1. trig. field. Qed.
Lemma D1f3_S a1 a2 eta :
  D1f3 e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = - D1f3 (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof. unfold D1f3. rewrite w_S. trig. unfold Rdiv. ring. Qed.
Lemma D2f3_S a1 a2 eta :
  D2f3 e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = D2f3 (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof. unfold D2f3. rewrite w_S. unfold Rdiv. ring. Qed.

(* H_g_bar(S x) = diag(1, 1, -1) H_g_bar(x) diag(1, 1, -1), entry by entry (row-major):
   entry (i, j) of the left side is s_i s_j times entry (i, j) of H_g_bar(x), s = (1, 1, -1). *)
Theorem sign_mirror_Hg_bar a1 a2 eta :
  let p := PI - a1 in let m := - eta in
  cos (f3 e1 e2 e3 e4 mu p a2 m) = 1 * cos (f3 (- e1) e2 (- e3) e4 mu a1 a2 eta) /\
  - D1f1 e1 p a2 m = 1 * - D1f1 (- e1) a1 a2 eta /\
  - D2f1 e3 p a2 m = -1 * - D2f1 (- e3) a1 a2 eta /\
  sin (f3 e1 e2 e3 e4 mu p a2 m) = 1 * sin (f3 (- e1) e2 (- e3) e4 mu a1 a2 eta) /\
  - D1f2 e1 e2 e3 e4 mu p a2 m = 1 * - D1f2 (- e1) e2 (- e3) e4 mu a1 a2 eta /\
  - D2f2 e1 e3 e4 mu p a2 m = -1 * - D2f2 (- e1) (- e3) e4 mu a1 a2 eta /\
  x4_star e1 e2 e3 e4 mu p a2 m = -1 * x4_star (- e1) e2 (- e3) e4 mu a1 a2 eta /\
  - D1f3 e1 e2 e3 e4 mu p a2 m = -1 * - D1f3 (- e1) e2 (- e3) e4 mu a1 a2 eta /\
  - D2f3 e1 e2 e3 e4 mu p a2 m = 1 * - D2f3 (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof.
  intros p m. unfold p, m.
  rewrite f3_S, D1f1_S, D2f1_S, D1f2_S, D2f2_S, x4_S, D1f3_S, D2f3_S.
  repeat split; ring.
Qed.

Theorem sign_mirror_det a1 a2 eta :
  det_Hg_bar e1 e2 e3 e4 mu (PI - a1) a2 (- eta) = det_Hg_bar (- e1) e2 (- e3) e4 mu a1 a2 eta.
Proof.
  unfold det_Hg_bar.
  rewrite f3_S, D1f1_S, D2f1_S, D1f2_S, D2f2_S, x4_S, D1f3_S, D2f3_S.
  unfold det3. ring.
Qed.

(* --- M: mu = 0, the same case at x and at M x. --- *)

Lemma w_M a1 a2 eta : w e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = w e1 e2 e3 e4 0 a1 a2 eta.
Proof. unfold w, fc1, fc3. trig. field. Qed.

Lemma f1_M a1 a2 eta : f1 e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = - f1 e1 e2 e3 e4 0 a1 a2 eta.
Proof. unfold f1, Psi1, fc1. trig. field. Qed.
Lemma f2_M a1 a2 eta : f2 e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = - f2 e1 e2 e3 e4 0 a1 a2 eta.
Proof. unfold f2, Psi2, fc1, fc4. trig. field. Qed.
Lemma f3_M a1 a2 eta : f3 e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = f3 e1 e2 e3 e4 0 a1 a2 eta.
Proof. unfold f3, Psi3. f_equal. unfold fc1, fc3. trig. field. Qed.
Lemma x4_M a1 a2 eta :
  x4_star e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = - x4_star e1 e2 e3 e4 0 a1 a2 eta.
Proof.
  unfold x4_star, f4, Psi4.
  replace (fc3 e1 e2 e4 (PI + a1) (- a2) + - eta * fc1 e1 e3 0 (PI + a1) (- a2))
    with (fc3 e1 e2 e4 a1 a2 + eta * fc1 e1 e3 0 a1 a2)
    by (unfold fc1, fc3; trig; field).
  unfold fc2. trig. unfold Rdiv. ring.
Qed.

Lemma D1f1_M a1 a2 eta : D1f1 e1 (PI + a1) (- a2) (- eta) = - D1f1 e1 a1 a2 eta.
Proof. unfold D1f1. trig. field. Qed.
Lemma D2f1_M a1 a2 eta : D2f1 e3 (PI + a1) (- a2) (- eta) = D2f1 e3 a1 a2 eta.
Proof. unfold D2f1. trig. field. Qed.
Lemma D1f2_M a1 a2 eta :
  D1f2 e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = - D1f2 e1 e2 e3 e4 0 a1 a2 eta.
Proof. unfold D1f2, fc1. trig. field. Qed.
Lemma D2f2_M a1 a2 eta :
  D2f2 e1 e3 e4 0 (PI + a1) (- a2) (- eta) = D2f2 e1 e3 e4 0 a1 a2 eta.
Proof. unfold D2f2, fc1. trig. field. Qed.
Lemma D1f3_M a1 a2 eta :
  D1f3 e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = D1f3 e1 e2 e3 e4 0 a1 a2 eta.
Proof. unfold D1f3. rewrite w_M. trig. unfold Rdiv. ring. Qed.
Lemma D2f3_M a1 a2 eta :
  D2f3 e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = - D2f3 e1 e2 e3 e4 0 a1 a2 eta.
Proof. unfold D2f3. rewrite w_M. trig. unfold Rdiv. ring. Qed.

(* H_g_bar(M x) = diag(1, 1, -1) H_g_bar(x) diag(1, -1, 1), entry by entry (row-major):
   entry (i, j) of the left side is r_i c_j times entry (i, j) of H_g_bar(x), r = (1, 1, -1),
   c = (1, -1, 1). *)
Theorem mu0_mirror_Hg_bar a1 a2 eta :
  let p := PI + a1 in let q := - a2 in let m := - eta in
  cos (f3 e1 e2 e3 e4 0 p q m) = 1 * cos (f3 e1 e2 e3 e4 0 a1 a2 eta) /\
  - D1f1 e1 p q m = -1 * - D1f1 e1 a1 a2 eta /\
  - D2f1 e3 p q m = 1 * - D2f1 e3 a1 a2 eta /\
  sin (f3 e1 e2 e3 e4 0 p q m) = 1 * sin (f3 e1 e2 e3 e4 0 a1 a2 eta) /\
  - D1f2 e1 e2 e3 e4 0 p q m = -1 * - D1f2 e1 e2 e3 e4 0 a1 a2 eta /\
  - D2f2 e1 e3 e4 0 p q m = 1 * - D2f2 e1 e3 e4 0 a1 a2 eta /\
  x4_star e1 e2 e3 e4 0 p q m = -1 * x4_star e1 e2 e3 e4 0 a1 a2 eta /\
  - D1f3 e1 e2 e3 e4 0 p q m = 1 * - D1f3 e1 e2 e3 e4 0 a1 a2 eta /\
  - D2f3 e1 e2 e3 e4 0 p q m = -1 * - D2f3 e1 e2 e3 e4 0 a1 a2 eta.
Proof.
  intros p q m. unfold p, q, m.
  rewrite f3_M, D1f1_M, D2f1_M, D1f2_M, D2f2_M, x4_M, D1f3_M, D2f3_M.
  repeat split; ring.
Qed.

Theorem mu0_mirror_det a1 a2 eta :
  det_Hg_bar e1 e2 e3 e4 0 (PI + a1) (- a2) (- eta) = det_Hg_bar e1 e2 e3 e4 0 a1 a2 eta.
Proof.
  unfold det_Hg_bar.
  rewrite f3_M, D1f1_M, D2f1_M, D1f2_M, D2f2_M, x4_M, D1f3_M, D2f3_M.
  unfold det3. ring.
Qed.

End Symmetries.
