(* Morin & Samson, "Feedback control of a motorized skateboard", IEEE TAC 2018, Sec. IV.E:
   the exact set of (e1, e2, e3, e4) for which H_g_bar of (18)-(19), built on the transverse
   functions (35)-(37), is invertible for every alpha in T^2 and every eta_bar, whatever mu.

   Everything is stated on det_Hg_bar of Skateproof.v (the paper's definitions, shared with the
   per-parameter-set proofs), through its lemma det_Hg_bar_Nc:
     det_Hg_bar a1 a2 eta = Nc a1 a2 / den (w a1 a2 eta),   den > 0,
     Nc a1 a2 = e1 e2 e3 e4 / 4 + e1^2 e2 e4 / 3 s1 s2 - e1^2 e2^2 e3 / 12 c1 s1 c2.
   With x = e3 / e1 and z = e4 / (e1 e2), Nc = e1^3 e2^2 / 12 * M where
     M = 3 x z + s1 (4 z s2 - x c1 c2).
   For fixed a1, a2 |-> s1 (4 z s2 - x c1 c2) sweeps [-R, R] with (Cauchy-Schwarz)
     R^2 = g(u) = u (16 z^2 + x^2 (1 - u)),   u = s1^2 in [0, 1],
   so Nc has no zero on T^2 iff max_{[0,1]} g < 9 x^2 z^2; solving that quadratic problem in u
   gives the region
     |x| > 4/3  and  |z| > zmin x = 3/16 (x^2 - |x| sqrt (x^2 - 16/9)).
   Equivalently (region_poly): |x| > 4/3 and (x^2 <= 16 z^2 or 16 z^2 + x^2 < 6 x^2 |z|);
   also zmin x = |x| / (3 (|x| + sqrt (x^2 - 16/9))), decreasing from 1/3 at |x| = 4/3 towards 1/6.
   The paper's (38) is the stronger |x| > 4/3, |z| > |x| / (6 |x| - 8) (cond38_region).

   No numeric bound here needs Coq.Interval: the counterexample and the Section V set are
   decided by lra on rationals, through region_poly or (38). Keeping interval out keeps the
   axioms of these theorems to those of Coq's reals (Assumptions.v); interval's reflection
   would add the kernel's primitive-float and Int63 specifications. *)
Require Import Reals Lra Psatz.
From Skateproof Require Import Skateproof.
Open Scope R_scope.

Definition zmin x := 3 / 16 * (x ^ 2 - Rabs x * sqrt (x ^ 2 - 16 / 9)).
Definition region x z := 4 / 3 < Rabs x /\ zmin x < Rabs z.

(* The normalised numerator and the square of its alpha2-amplitude. *)
Definition M x z s1 c1 s2 c2 := 3 * x * z + 4 * z * s1 * s2 - x * s1 * c1 * c2.
Definition g x z u := u * (16 * z ^ 2 + x ^ 2 * (1 - u)).

(* --- Real-arithmetic core: no trigonometry. --- *)

(* Cauchy-Schwarz on the unit circle: |a s + b c| <= sqrt (a^2 + b^2). *)
Lemma cs2 a b s c : s ^ 2 + c ^ 2 = 1 -> (a * s + b * c) ^ 2 <= a ^ 2 + b ^ 2.
Proof.
  intros H.
  assert (E : (a * s + b * c) ^ 2 + (a * c - b * s) ^ 2 = (a ^ 2 + b ^ 2) * (s ^ 2 + c ^ 2))
    by ring.
  rewrite H, Rmult_1_r in E. pose proof (pow2_ge_0 (a * c - b * s)). lra.
Qed.

(* The region in polynomial form, a = |x|, b = |z|: the boundary b = zmin is the smaller root
   of 16 b^2 - 6 a^2 b + a^2, and zmin < a/4 < the larger root (a/4 is where the maximum of g
   on [0, 1] moves from the interior, u* = (16 b^2 + a^2) / (2 a^2), to u = 1). *)
Lemma zmin_poly a b : 4 / 3 < a -> 0 <= b ->
  (3 / 16 * (a ^ 2 - a * sqrt (a ^ 2 - 16 / 9)) < b <->
   a ^ 2 <= 16 * b ^ 2 \/ 16 * b ^ 2 + a ^ 2 < 6 * a ^ 2 * b).
Proof.
  intros Ha Hb.
  set (s := sqrt (a ^ 2 - 16 / 9)).
  assert (Hs0 : 0 <= s) by apply sqrt_pos.
  assert (Hs2 : s ^ 2 = a ^ 2 - 16 / 9) by (unfold s; rewrite pow2_sqrt; nra).
  assert (Hsa : s < a) by nra.
  assert (Hsb : a - 4 / 3 < s) by nra.
  set (rm := 3 / 16 * (a ^ 2 - a * s)).
  set (rp := 3 / 16 * (a ^ 2 + a * s)).
  assert (Hq : 16 * b ^ 2 + a ^ 2 - 6 * a ^ 2 * b = 16 * (b - rm) * (b - rp)).
  { assert (E : 16 * (b - rm) * (b - rp)
              = 16 * b ^ 2 + a ^ 2 - 6 * a ^ 2 * b + 9 / 16 * a ^ 2 * (a ^ 2 - 16 / 9 - s ^ 2))
      by (unfold rm, rp; field).
    rewrite E, Hs2. field. }
  assert (Hrm : rm < a / 4).
  { unfold rm. assert (0 < a * (s - (a - 4 / 3))) by (apply Rmult_lt_0_compat; lra). nra. }
  assert (Hrp : a / 4 < rp).
  { unfold rp. assert (0 <= a * s) by (apply Rmult_le_pos; lra). nra. }
  split.
  - intros H. destruct (Rle_lt_dec (a / 4) b) as [H4 | H4].
    + left. nra.
    + right. assert (0 < b - rm) by lra. assert (b - rp < 0) by lra.
      assert ((b - rm) * (b - rp) < 0) by nra. lra.
  - intros [H | H].
    + assert (a / 4 <= b) by nra. fold s rm. lra.
    + fold s rm. destruct (Rle_lt_dec b rm) as [H1 | H1]; [exfalso | exact H1].
      assert (0 <= (rm - b) * (rp - b)) by (apply Rmult_le_pos; lra). nra.
Qed.

Lemma zmin_pos x : 4 / 3 < Rabs x -> 0 < zmin x.
Proof.
  intros Ha. unfold zmin. rewrite <- pow2_abs. set (a := Rabs x) in *. clearbody a.
  set (s := sqrt (a ^ 2 - 16 / 9)).
  assert (0 <= s) by apply sqrt_pos.
  assert (s ^ 2 = a ^ 2 - 16 / 9) by (unfold s; rewrite pow2_sqrt; nra).
  assert (s < a) by nra.
  assert (0 < a * (a - s)) by (apply Rmult_lt_0_compat; lra). nra.
Qed.

(* Region in polynomial form, on x and z themselves. *)
Lemma region_poly x z : region x z <->
  4 / 3 < Rabs x /\ (x ^ 2 <= 16 * z ^ 2 \/ 16 * z ^ 2 + x ^ 2 < 6 * x ^ 2 * Rabs z).
Proof.
  unfold region, zmin. rewrite <- (pow2_abs x), <- (pow2_abs z).
  split; intros [Ha H]; split; try exact Ha;
    [apply (zmin_poly (Rabs x) (Rabs z) Ha (Rabs_pos z)) |
     apply (zmin_poly (Rabs x) (Rabs z) Ha (Rabs_pos z))]; exact H.
Qed.

Lemma sq_pos t : t <> 0 -> 0 < t ^ 2.
Proof. intros H. rewrite <- Rsqr_pow2. now apply Rsqr_pos_lt. Qed.

(* (<=) of the main theorem, core. The maximum of g on [0, 1]: g(1) = 16 z^2 when
   x^2 <= 16 z^2, else g(u* ) = (16 z^2 + x^2)^2 / (4 x^2) at u* = (16 z^2 + x^2) / (2 x^2). *)
Definition gmax x z :=
  if Rle_dec (x ^ 2) (16 * z ^ 2) then 16 * z ^ 2 else (16 * z ^ 2 + x ^ 2) ^ 2 / (4 * x ^ 2).

Lemma g_le_gmax x z u : x <> 0 -> 0 <= u <= 1 -> g x z u <= gmax x z.
Proof.
  intros Hx Hu. pose proof (sq_pos x Hx) as Hx2. unfold g, gmax.
  destruct (Rle_dec (x ^ 2) (16 * z ^ 2)) as [H | H].
  - assert (x ^ 2 * u <= x ^ 2 * 1) by (apply Rmult_le_compat_l; lra).
    assert (0 <= (1 - u) * (16 * z ^ 2 - x ^ 2 * u)) by (apply Rmult_le_pos; lra).
    nra.
  - set (K := 16 * z ^ 2 + x ^ 2).
    assert (E : 4 * x ^ 2 * (u * (16 * z ^ 2 + x ^ 2 * (1 - u)))
                = K ^ 2 - (2 * x ^ 2 * u - K) ^ 2) by (unfold K; ring).
    apply (Rmult_le_reg_l (4 * x ^ 2)); [lra |].
    replace (4 * x ^ 2 * (K ^ 2 / (4 * x ^ 2))) with (K ^ 2) by (field; lra).
    rewrite E. pose proof (pow2_ge_0 (2 * x ^ 2 * u - K)). lra.
Qed.

Lemma gmax_nonneg x z : 0 <= gmax x z.
Proof.
  unfold gmax. destruct (Rle_dec (x ^ 2) (16 * z ^ 2)).
  - pose proof (pow2_ge_0 z). lra.
  - assert (0 < x ^ 2) by (pose proof (pow2_ge_0 z); lra).
    apply Rmult_le_pos; [apply pow2_ge_0 | left; apply Rinv_0_lt_compat; lra].
Qed.

(* On the region the maximum of g stays below 9 x^2 z^2. *)
Lemma gmax_lt x z : region x z -> gmax x z < 9 * x ^ 2 * z ^ 2.
Proof.
  intros Hr. pose proof (zmin_pos x (proj1 Hr)) as Hz0.
  pose proof (proj1 Hr) as Ha.
  assert (Hb0 : 0 < Rabs z) by (destruct Hr; lra).
  apply region_poly in Hr as [_ H].
  unfold gmax. rewrite <- (pow2_abs x), <- (pow2_abs z) in *.
  set (a := Rabs x) in *. set (b := Rabs z) in *. clearbody a b.
  assert (0 < a ^ 2) by nra.
  destruct (Rle_dec (a ^ 2) (16 * b ^ 2)) as [H16 | H16].
  - assert (16 / 9 < a ^ 2) by nra.
    assert (0 < b ^ 2) by (apply pow_lt; lra).
    nra.
  - destruct H as [H | H]; [contradiction |].
    set (K := 16 * b ^ 2 + a ^ 2) in *.
    assert (0 < K) by (unfold K; nra).
    assert (K ^ 2 < (6 * a ^ 2 * b) ^ 2) by nra.
    apply (Rmult_lt_reg_l (4 * a ^ 2)); [lra |].
    replace (4 * a ^ 2 * (K ^ 2 / (4 * a ^ 2))) with (K ^ 2) by (field; lra).
    replace (4 * a ^ 2 * (9 * a ^ 2 * b ^ 2)) with ((6 * a ^ 2 * b) ^ 2) by ring. lra.
Qed.

Lemma sq_le_bound p c : 0 <= c -> p ^ 2 <= c ^ 2 -> - c <= p <= c.
Proof.
  intros Hc H. split.
  - destruct (Rle_lt_dec (- c) p) as [Hp | Hp]; [exact Hp | exfalso].
    assert (0 < (- c - p) * (c - p)) by (apply Rmult_lt_0_compat; lra). nra.
  - destruct (Rle_lt_dec p c) as [Hp | Hp]; [exact Hp | exfalso].
    assert (0 < (p - c) * (p + c)) by (apply Rmult_lt_0_compat; lra). nra.
Qed.

Lemma sq_bound p c : 0 <= c -> p ^ 2 < c ^ 2 -> - c < p < c.
Proof.
  intros Hc H. split.
  - destruct (Rle_lt_dec p (- c)) as [Hp | Hp]; [exfalso | exact Hp].
    assert (0 <= (- c - p) * (c - p)) by (apply Rmult_le_pos; lra). nra.
  - destruct (Rle_lt_dec c p) as [Hp | Hp]; [exfalso | exact Hp].
    assert (0 <= (p - c) * (p + c)) by (apply Rmult_le_pos; lra). nra.
Qed.

Lemma region_x_nonzero x z : region x z -> x <> 0.
Proof. intros [Ha _] E. rewrite E, Rabs_R0 in Ha. lra. Qed.

(* Cauchy-Schwarz in a2 (cs2), then the maximum of g in u = s1^2 (g_le_gmax): the square of
   the alpha-dependent part of M is at most gmax, on all of T^2. *)
Lemma P_bound x z s1 c1 s2 c2 : x <> 0 -> s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 ->
  (4 * z * s1 * s2 - x * s1 * c1 * c2) ^ 2 <= gmax x z.
Proof.
  intros Hx H1 H2.
  pose proof (cs2 (4 * z * s1) (- (x * s1 * c1)) s2 c2 H2) as CS.
  assert (Hu : 0 <= s1 ^ 2 <= 1) by nra.
  pose proof (g_le_gmax x z (s1 ^ 2) Hx Hu) as G.
  unfold g in G. replace (1 - s1 ^ 2) with (c1 ^ 2) in G by lra.
  assert (E : (4 * z * s1) ^ 2 + (- (x * s1 * c1)) ^ 2
              = s1 ^ 2 * (16 * z ^ 2 + x ^ 2 * c1 ^ 2)) by ring.
  replace (4 * z * s1 * s2 - x * s1 * c1 * c2) with (4 * z * s1 * s2 + - (x * s1 * c1) * c2)
    by ring.
  lra.
Qed.

(* (<=) of the main theorem: M has the sign of x z on the region, for every alpha. *)
Lemma M_sign x z s1 c1 s2 c2 : region x z -> s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 ->
  0 < x * z * M x z s1 c1 s2 c2.
Proof.
  intros Hr H1 H2.
  pose proof (Rle_lt_trans _ _ _ (P_bound x z s1 c1 s2 c2 (region_x_nonzero x z Hr) H1 H2)
                (gmax_lt x z Hr)) as HP.
  set (P := 4 * z * s1 * s2 - x * s1 * c1 * c2) in *.
  replace (x * z * M x z s1 c1 s2 c2) with (x * z * (3 * (x * z) + P)) by (unfold M, P; ring).
  assert (HP9 : P ^ 2 < (3 * Rabs (x * z)) ^ 2)
    by (replace ((3 * Rabs (x * z)) ^ 2) with (9 * Rabs (x * z) ^ 2) by ring;
        rewrite pow2_abs; replace (9 * (x * z) ^ 2) with (9 * x ^ 2 * z ^ 2) by ring; exact HP).
  clearbody P. generalize dependent (x * z). intros q HP9.
  destruct (sq_bound P (3 * Rabs q)) as [Hl Hh]; [pose proof (Rabs_pos q); lra | exact HP9 |].
  destruct (Rlt_le_dec 0 q) as [Hq0 | Hq0].
  - rewrite Rabs_pos_eq in Hl by lra. apply Rmult_lt_0_compat; lra.
  - destruct (Req_dec q 0) as [E | E].
    + rewrite E, Rabs_R0 in HP9. pose proof (pow2_ge_0 P). lra.
    + rewrite Rabs_left in Hh by lra.
      replace (q * (3 * q + P)) with ((- q) * (- (3 * q + P))) by ring.
      apply Rmult_lt_0_compat; lra.
Qed.

(* (=>) of the main theorem, core: off the region some u in (0, 1] has g(u) >= 9 x^2 z^2. *)
Lemma not_region_witness x z : x <> 0 -> z <> 0 -> ~ region x z ->
  exists u, 0 < u <= 1 /\ 9 * x ^ 2 * z ^ 2 <= g x z u.
Proof.
  intros Hx Hz Hn. unfold g. rewrite <- (pow2_abs x), <- (pow2_abs z).
  assert (Ha0 : 0 < Rabs x) by (apply Rabs_pos_lt; exact Hx).
  assert (Hb0 : 0 < Rabs z) by (apply Rabs_pos_lt; exact Hz).
  destruct (Rle_lt_dec (Rabs x) (4 / 3)) as [Ha | Ha].
  - (* |x| <= 4/3: u = 1, i.e. a1 = pi/2 *)
    exists 1. split; [lra |].
    set (a := Rabs x) in *. set (b := Rabs z) in *. clearbody a b.
    replace (1 * (16 * b ^ 2 + a ^ 2 * (1 - 1))) with (16 * b ^ 2) by ring.
    assert (a ^ 2 <= 16 / 9) by nra.
    assert (0 < b ^ 2) by (apply pow_lt; lra).
    nra.
  - assert (Hb : ~ (zmin x < Rabs z)) by (intros H; apply Hn; split; assumption).
    unfold zmin in Hb. rewrite <- (pow2_abs x) in Hb.
    rewrite (zmin_poly (Rabs x) (Rabs z) Ha (Rabs_pos z)) in Hb.
    set (a := Rabs x) in *. set (b := Rabs z) in *. clearbody a b.
    assert (H16 : 16 * b ^ 2 < a ^ 2) by (apply Rnot_le_lt; intros H; apply Hb; now left).
    assert (H6 : 6 * a ^ 2 * b <= 16 * b ^ 2 + a ^ 2)
      by (apply Rnot_lt_le; intros H; apply Hb; now right).
    assert (Ha2 : 0 < a ^ 2) by nra.
    (* u* = (16 z^2 + x^2) / (2 x^2), interior because 16 z^2 < x^2 *)
    set (K := 16 * b ^ 2 + a ^ 2) in *.
    exists (K / (2 * a ^ 2)). split.
    + split; [apply Rdiv_lt_0_compat; unfold K; nra |].
      apply (Rmult_le_reg_r (2 * a ^ 2)); [lra |].
      unfold Rdiv. rewrite Rmult_assoc, Rinv_l, Rmult_1_r by lra. unfold K. lra.
    + replace (K / (2 * a ^ 2) * (16 * b ^ 2 + a ^ 2 * (1 - K / (2 * a ^ 2))))
        with (K ^ 2 / (4 * a ^ 2)) by (unfold K; field; lra).
      apply (Rmult_le_reg_r (4 * a ^ 2)); [lra |].
      replace (K ^ 2 / (4 * a ^ 2) * (4 * a ^ 2)) with (K ^ 2) by (field; lra).
      replace (9 * a ^ 2 * b ^ 2 * (4 * a ^ 2)) with ((6 * a ^ 2 * b) ^ 2) by ring.
      assert (0 <= 6 * a ^ 2 * b) by (apply Rmult_le_pos; lra).
      apply pow_incr. lra.
Qed.

(* --- Angles. --- *)

(* Every point of the unit circle is (sin t, cos t): t = acos q or - acos q (Ratan). This is
   what makes the witness of (=>) explicit: no intermediate value theorem is needed. *)
Lemma angle_of p q : p ^ 2 + q ^ 2 = 1 -> exists t, sin t = p /\ cos t = q.
Proof.
  intros H. assert (Hq : -1 <= q <= 1) by nra.
  assert (E : sqrt (1 - q²) = Rabs p).
  { rewrite Rsqr_pow2. replace (1 - q ^ 2) with (Rabs p ^ 2) by (rewrite pow2_abs; lra).
    apply sqrt_pow2, Rabs_pos. }
  destruct (Rle_lt_dec 0 p) as [Hp | Hp].
  - exists (acos q). rewrite sin_acos, cos_acos, E, Rabs_pos_eq by lra. now split.
  - exists (- acos q). rewrite sin_neg, cos_neg, sin_acos, cos_acos, E, Rabs_left by lra.
    split; [ring | reflexivity].
Qed.

(* Off the region: alpha with M = 0. a1 from (sqrt u, sqrt (1 - u)); then with A = 4 z s1,
   B = - x s1 c1, C = 3 x z, G = A^2 + B^2 = g(u) >= C^2, the point
   (s2, c2) = ((- C A + r B) / G, (- C B - r A) / G), r = sqrt (G - C^2), is on the unit circle
   and has A s2 + B c2 = - C. *)
Lemma M_zero x z u : 0 < u <= 1 -> 0 < 9 * x ^ 2 * z ^ 2 <= g x z u ->
  exists a1 a2, M x z (sin a1) (cos a1) (sin a2) (cos a2) = 0.
Proof.
  intros Hu [HC HG].
  set (s1 := sqrt u). set (c1 := sqrt (1 - u)).
  assert (Hs1 : s1 ^ 2 = u) by (unfold s1; apply pow2_sqrt; lra).
  assert (Hc1 : c1 ^ 2 = 1 - u) by (unfold c1; apply pow2_sqrt; lra).
  destruct (angle_of s1 c1) as [a1 [Ha1s Ha1c]]; [lra |].
  set (A := 4 * z * s1). set (B := - (x * s1 * c1)). set (C := 3 * x * z).
  assert (HAB : A ^ 2 + B ^ 2 = g x z u).
  { unfold A, B, g.
    replace ((4 * z * s1) ^ 2 + (- (x * s1 * c1)) ^ 2) with (s1 ^ 2 * (16 * z ^ 2 + x ^ 2 * c1 ^ 2))
      by ring.
    now rewrite Hs1, Hc1. }
  set (G := g x z u) in *.
  assert (HC2 : C ^ 2 = 9 * x ^ 2 * z ^ 2) by (unfold C; ring).
  assert (HG0 : 0 < G) by lra.
  set (r := sqrt (G - C ^ 2)).
  assert (Hr : r ^ 2 = G - C ^ 2) by (unfold r; apply pow2_sqrt; lra).
  set (s2 := (- C * A + r * B) / G). set (c2 := (- C * B - r * A) / G).
  assert (Hcirc : s2 ^ 2 + c2 ^ 2 = 1).
  { unfold s2, c2.
    replace (((- C * A + r * B) / G) ^ 2 + ((- C * B - r * A) / G) ^ 2)
      with ((C ^ 2 + r ^ 2) * (A ^ 2 + B ^ 2) / G ^ 2) by (field; lra).
    rewrite Hr, HAB. field. lra. }
  destruct (angle_of s2 c2 Hcirc) as [a2 [Ha2s Ha2c]].
  exists a1, a2. rewrite Ha1s, Ha1c, Ha2s, Ha2c.
  unfold M. fold s1 c1.
  replace (3 * x * z + 4 * z * s1 * s2 - x * s1 * c1 * c2) with (C + A * s2 + B * c2)
    by (unfold A, B, C; ring).
  unfold s2, c2.
  replace (C + A * ((- C * A + r * B) / G) + B * ((- C * B - r * A) / G))
    with (C * (G - (A ^ 2 + B ^ 2)) / G) by (field; lra).
  rewrite HAB. unfold Rdiv. ring.
Qed.

(* --- Back to the paper's determinant. --- *)

Lemma Nc_M e1 e2 e3 e4 a1 a2 : e1 <> 0 -> e2 <> 0 ->
  Nc e1 e2 e3 e4 a1 a2
  = e1 ^ 3 * e2 ^ 2 / 12 * M (e3 / e1) (e4 / (e1 * e2)) (sin a1) (cos a1) (sin a2) (cos a2).
Proof. intros H1 H2. unfold Nc, M. field. auto. Qed.

Lemma sin2_cos2_pow t : sin t ^ 2 + cos t ^ 2 = 1.
Proof. rewrite <- !Rsqr_pow2. apply sin2_cos2. Qed.

(* The main theorem. For nonzero e1..e4, every mu and every eta_bar:
     (for all alpha in T^2, det H_g_bar(alpha, eta_bar) <> 0) <-> region (e3/e1) (e4/(e1 e2)).
   (<=): det_Hg_bar_Nc, Nc_M, then M_sign: P_bound (Cauchy-Schwarz cs2 in a2, then
         g_le_gmax, the quadratic in u = sin^2 a1 on [0, 1]) and gmax_lt.
   (=>): by contraposition (region is decidable, Rlt_dec): not_region_witness gives u with
         g(u) >= 9 x^2 z^2, M_zero turns it into an explicit alpha (acos, angle_of) with
         M = 0, hence det = 0 there. *)
Theorem transverse_iff_region e1 e2 e3 e4 mu eta :
  e1 <> 0 -> e2 <> 0 -> e3 <> 0 -> e4 <> 0 ->
  (forall a1 a2, det_Hg_bar e1 e2 e3 e4 mu a1 a2 eta <> 0) <->
  region (e3 / e1) (e4 / (e1 * e2)).
Proof.
  intros H1 H2 H3 H4. set (x := e3 / e1). set (z := e4 / (e1 * e2)).
  assert (Hx : x <> 0) by (unfold x; unfold Rdiv; apply Rmult_integral_contrapositive;
    split; [exact H3 | now apply Rinv_neq_0_compat]).
  assert (Hz : z <> 0) by (unfold z; unfold Rdiv; apply Rmult_integral_contrapositive;
    split; [exact H4 | apply Rinv_neq_0_compat; now apply Rmult_integral_contrapositive]).
  assert (Hk : e1 ^ 3 * e2 ^ 2 / 12 <> 0).
  { unfold Rdiv. apply Rmult_integral_contrapositive. split; [| lra].
    apply Rmult_integral_contrapositive; split; now apply pow_nonzero. }
  split.
  - intros Hall.
    (* region is decidable (Rlt_dec): either it holds or an explicit alpha kills det *)
    assert (Hdec : region x z \/ ~ region x z).
    { unfold region. destruct (Rlt_dec (4 / 3) (Rabs x)), (Rlt_dec (zmin x) (Rabs z)); tauto. }
    destruct Hdec as [Hr | Hn]; [exact Hr | exfalso].
    destruct (not_region_witness x z Hx Hz Hn) as [u [Hu Hg]].
    assert (HC : 0 < 9 * x ^ 2 * z ^ 2).
    { assert (0 < x ^ 2) by (apply sq_pos; exact Hx).
      assert (0 < z ^ 2) by (apply sq_pos; exact Hz). nra. }
    destruct (M_zero x z u Hu (conj HC Hg)) as [a1 [a2 HM]].
    apply (Hall a1 a2).
    rewrite det_Hg_bar_Nc, Nc_M by assumption. fold x z. rewrite HM.
    unfold Rdiv. ring.
  - intros Hr a1 a2.
    rewrite det_Hg_bar_Nc, Nc_M by assumption. fold x z.
    pose proof (M_sign x z _ _ _ _ Hr (sin2_cos2_pow a1) (sin2_cos2_pow a2)) as HM.
    pose proof (den_pos (w e1 e2 e3 e4 mu a1 a2 eta)) as Hd.
    unfold Rdiv. apply Rmult_integral_contrapositive. split.
    + apply Rmult_integral_contrapositive. split; [exact Hk |].
      intros E. rewrite E, Rmult_0_r in HM. lra.
    + apply Rinv_neq_0_compat. lra.
Qed.

(* The same with eta_bar quantified with alpha: transversality on T^2 x R. *)
Corollary transverse_all_eta_iff_region e1 e2 e3 e4 mu :
  e1 <> 0 -> e2 <> 0 -> e3 <> 0 -> e4 <> 0 ->
  (forall a1 a2 eta, det_Hg_bar e1 e2 e3 e4 mu a1 a2 eta <> 0) <->
  region (e3 / e1) (e4 / (e1 * e2)).
Proof.
  intros H1 H2 H3 H4. split.
  - intros Hall. apply (transverse_iff_region e1 e2 e3 e4 mu 0 H1 H2 H3 H4).
    intros a1 a2. apply Hall.
  - intros Hr a1 a2 eta. now apply (transverse_iff_region e1 e2 e3 e4 mu eta H1 H2 H3 H4).
Qed.

(* Sign. On the region det H_g_bar has the sign of e1 e2 e3 e4, everywhere on T^2 x R and
   for both mu: e1 e2 e3 e4 * Nc = (e1^3 e2^2)^2 / 12 * (x z M) and x z M > 0 (M_sign).
   (At a1 = 0, Nc = e1 e2 e3 e4 / 4 whatever the e's: the region is where that value's sign
   is never lost.) *)
Theorem det_Hg_bar_sign e1 e2 e3 e4 mu :
  e1 <> 0 -> e2 <> 0 -> region (e3 / e1) (e4 / (e1 * e2)) ->
  forall a1 a2 eta, 0 < e1 * e2 * e3 * e4 * det_Hg_bar e1 e2 e3 e4 mu a1 a2 eta.
Proof.
  intros H1 H2 Hr a1 a2 eta.
  rewrite det_Hg_bar_Nc, Nc_M by assumption.
  pose proof (M_sign _ _ _ _ _ _ Hr (sin2_cos2_pow a1) (sin2_cos2_pow a2)) as HM.
  pose proof (den_pos (w e1 e2 e3 e4 mu a1 a2 eta)) as Hd.
  set (m := M (e3 / e1) (e4 / (e1 * e2)) (sin a1) (cos a1) (sin a2) (cos a2)) in *.
  replace (e1 * e2 * e3 * e4 * (e1 ^ 3 * e2 ^ 2 / 12 * m / den (w e1 e2 e3 e4 mu a1 a2 eta)))
    with ((e1 ^ 3 * e2 ^ 2) ^ 2 / 12 * (e3 / e1 * (e4 / (e1 * e2)) * m)
          / den (w e1 e2 e3 e4 mu a1 a2 eta)) by (field; lra).
  assert (0 < (e1 ^ 3 * e2 ^ 2) ^ 2).
  { apply sq_pos, Rmult_integral_contrapositive; split; now apply pow_nonzero. }
  apply Rdiv_lt_0_compat; [| exact Hd].
  apply Rmult_lt_0_compat; [lra | exact HM].
Qed.

Corollary det_Hg_bar_pos e1 e2 e3 e4 mu :
  e1 <> 0 -> e2 <> 0 -> region (e3 / e1) (e4 / (e1 * e2)) -> 0 < e1 * e2 * e3 * e4 ->
  forall a1 a2 eta, 0 < det_Hg_bar e1 e2 e3 e4 mu a1 a2 eta.
Proof.
  intros H1 H2 Hr Hp a1 a2 eta.
  pose proof (det_Hg_bar_sign e1 e2 e3 e4 mu H1 H2 Hr a1 a2 eta). nra.
Qed.

Corollary det_Hg_bar_neg e1 e2 e3 e4 mu :
  e1 <> 0 -> e2 <> 0 -> region (e3 / e1) (e4 / (e1 * e2)) -> e1 * e2 * e3 * e4 < 0 ->
  forall a1 a2 eta, det_Hg_bar e1 e2 e3 e4 mu a1 a2 eta < 0.
Proof.
  intros H1 H2 Hr Hp a1 a2 eta.
  pose proof (det_Hg_bar_sign e1 e2 e3 e4 mu H1 H2 Hr a1 a2 eta). nra.
Qed.

(* --- Hypothesis 1 of Prop. 4.1 for every set of the region: inf |det H_g_bar| > 0 over
   T^2 x [-B, B], any bound B on |eta_bar_r| (Sec. IV.E asks eta_bar_r bounded). --- *)

(* A uniform margin: |M| >= 3 |x z| - sqrt (gmax x z) on all of T^2 (> 0 on the region). *)
Lemma M_margin x z s1 c1 s2 c2 : region x z -> s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 ->
  3 * Rabs (x * z) - sqrt (gmax x z) <= Rabs (M x z s1 c1 s2 c2).
Proof.
  intros Hr H1 H2.
  set (c := sqrt (gmax x z)).
  assert (Hc0 : 0 <= c) by apply sqrt_pos.
  assert (Hc2 : c ^ 2 = gmax x z) by (apply pow2_sqrt, gmax_nonneg).
  pose proof (P_bound x z s1 c1 s2 c2 (region_x_nonzero x z Hr) H1 H2) as HP.
  rewrite <- Hc2 in HP.
  set (P := 4 * z * s1 * s2 - x * s1 * c1 * c2) in *.
  destruct (sq_le_bound P c Hc0 HP) as [Hl Hh].
  replace (M x z s1 c1 s2 c2) with (3 * (x * z) + P) by (unfold M, P; ring).
  destruct (Rle_lt_dec 0 (x * z)) as [Hq | Hq].
  - rewrite (Rabs_pos_eq (x * z)) by lra.
    apply (Rle_trans _ (3 * (x * z) + P)); [lra | apply Rle_abs].
  - rewrite (Rabs_left (x * z)) by lra.
    apply (Rle_trans _ (- (3 * (x * z) + P))); [lra |].
    rewrite <- Rabs_Ropp. apply Rle_abs.
Qed.

Lemma abs_mul_bounded a t : -1 <= t <= 1 -> Rabs (a * t) <= Rabs a.
Proof.
  intros Ht. rewrite Rabs_mult. rewrite <- (Rmult_1_r (Rabs a)) at 2.
  apply Rmult_le_compat_l; [apply Rabs_pos | apply Rabs_le; lra].
Qed.

(* |w| <= W on T^2 x [-B, B]: w = f_c3 + eta f_c1 of (36)-(37). *)
Lemma w_bound e1 e2 e3 e4 mu B a1 a2 eta : Rabs eta <= B ->
  Rabs (w e1 e2 e3 e4 mu a1 a2 eta)
  <= Rabs (e1 * e2 / 4) + Rabs e4 + B * ((Rabs e1 + Rabs e3) * (1 + Rabs mu)).
Proof.
  intros HB. unfold w, fc3, fc1.
  assert (Hs : forall t, Rabs (sin t + mu) <= 1 + Rabs mu).
  { intros t. eapply Rle_trans; [apply Rabs_triang |].
    pose proof (SIN_bound t). apply Rplus_le_compat_r, Rabs_le. lra. }
  eapply Rle_trans; [apply Rabs_triang |].
  apply Rplus_le_compat.
  - unfold Rminus. eapply Rle_trans; [apply Rabs_triang |].
    apply Rplus_le_compat; [apply abs_mul_bounded, SIN_bound |].
    rewrite Rabs_Ropp. apply abs_mul_bounded, COS_bound.
  - rewrite Rabs_mult. apply Rmult_le_compat; [apply Rabs_pos | apply Rabs_pos | exact HB |].
    eapply Rle_trans; [apply Rabs_triang |]. rewrite !Rabs_mult.
    pose proof (Hs a1). pose proof (Hs a2).
    pose proof (Rabs_pos e1). pose proof (Rabs_pos e3).
    assert (Rabs e1 * Rabs (sin a1 + mu) <= Rabs e1 * (1 + Rabs mu))
      by (apply Rmult_le_compat_l; lra).
    assert (Rabs e3 * Rabs (sin a2 + mu) <= Rabs e3 * (1 + Rabs mu))
      by (apply Rmult_le_compat_l; lra).
    lra.
Qed.

(* Hypothesis 1 of Prop. 4.1, uniformly: on the region, for every bound B on |eta_bar_r|,
   inf over T^2 x [-B, B] of |det H_g_bar| >= L > 0, with L explicit:
   |e1^3 e2^2| / 12 (3 |x z| - sqrt (gmax x z)) / den W, W the bound of w_bound. *)
Theorem region_inf_det_pos e1 e2 e3 e4 mu B :
  e1 <> 0 -> e2 <> 0 -> region (e3 / e1) (e4 / (e1 * e2)) -> 0 <= B ->
  exists L, 0 < L /\ forall a1 a2 eta, Rabs eta <= B ->
    L <= Rabs (det_Hg_bar e1 e2 e3 e4 mu a1 a2 eta).
Proof.
  intros H1 H2 Hr HB.
  set (x := e3 / e1) in *. set (z := e4 / (e1 * e2)) in *.
  set (W := Rabs (e1 * e2 / 4) + Rabs e4 + B * ((Rabs e1 + Rabs e3) * (1 + Rabs mu))).
  set (m := 3 * Rabs (x * z) - sqrt (gmax x z)).
  set (k := Rabs (e1 ^ 3 * e2 ^ 2 / 12)).
  assert (Hm : 0 < m).
  { unfold m. pose proof (gmax_lt x z Hr) as G. pose proof (gmax_nonneg x z).
    assert (E : 9 * x ^ 2 * z ^ 2 = (3 * Rabs (x * z)) ^ 2)
      by (replace ((3 * Rabs (x * z)) ^ 2) with (9 * Rabs (x * z) ^ 2) by ring;
          rewrite pow2_abs; ring).
    rewrite E, <- (pow2_sqrt (gmax x z)) in G by lra.
    pose proof (sqrt_pos (gmax x z)). pose proof (Rabs_pos (x * z)).
    destruct (sq_bound (sqrt (gmax x z)) (3 * Rabs (x * z))); lra. }
  assert (Hk : 0 < k).
  { unfold k. apply Rabs_pos_lt. unfold Rdiv. apply Rmult_integral_contrapositive.
    split; [| lra]. apply Rmult_integral_contrapositive; split; now apply pow_nonzero. }
  pose proof (den_pos W) as HdW.
  exists (k * m / den W). split; [apply Rdiv_lt_0_compat; [nra | exact HdW] |].
  intros a1 a2 eta Heta.
  rewrite det_Hg_bar_Nc, Nc_M by assumption. fold x z.
  pose proof (M_margin x z _ _ _ _ Hr (sin2_cos2_pow a1) (sin2_cos2_pow a2)) as HM.
  fold m in HM.
  set (wv := w e1 e2 e3 e4 mu a1 a2 eta).
  pose proof (den_pos wv) as Hd.
  assert (Hdw : den wv <= den W).
  { apply den_mono. pose proof (w_bound e1 e2 e3 e4 mu B a1 a2 eta Heta) as Hw.
    fold W wv in Hw. rewrite <- (pow2_abs wv).
    apply pow_incr. split; [apply Rabs_pos | exact Hw]. }
  assert (E : forall a d, 0 < d -> Rabs (a / d) = Rabs a / d).
  { intros a d Hd'. unfold Rdiv. rewrite Rabs_mult, Rabs_inv, (Rabs_pos_eq d) by lra.
    reflexivity. }
  rewrite E by exact Hd. rewrite Rabs_mult. fold k.
  set (Mv := Rabs (M x z (sin a1) (cos a1) (sin a2) (cos a2))) in *.
  unfold Rdiv.
  apply Rmult_le_compat; [nra | left; apply Rinv_0_lt_compat; exact HdW | |].
  - apply Rmult_le_compat_l; lra.
  - apply Rinv_le_contravar; lra.
Qed.

(* --- (38), the paper's sufficient condition, as printed:
     |e3| > 4/3 |e1|,  |e4| > |e2| / (2 (3/|e1| - 4/|e3|)) > 0. --- *)
Definition cond38 e1 e2 e3 e4 :=
  Rabs e3 > 4 / 3 * Rabs e1 /\
  Rabs e4 > Rabs e2 / (2 * (3 / Rabs e1 - 4 / Rabs e3)) /\
  Rabs e2 / (2 * (3 / Rabs e1 - 4 / Rabs e3)) > 0.

(* (38) => region. In a = |x|, b = |z|, (38) reads a > 4/3, b > a / (6 a - 8), and
   a / (6 a - 8) >= zmin x because 3 sqrt (a^2 - 16/9) >= 3 a - 8 (trivial for a <= 8/3,
   and for a > 8/3 it squares to a >= 5/3). *)
Theorem cond38_region e1 e2 e3 e4 : e1 <> 0 -> e2 <> 0 ->
  cond38 e1 e2 e3 e4 -> region (e3 / e1) (e4 / (e1 * e2)).
Proof.
  intros H1 H2 [C1 [C2 _]].
  assert (P1 : 0 < Rabs e1) by (apply Rabs_pos_lt; exact H1).
  assert (P2 : 0 < Rabs e2) by (apply Rabs_pos_lt; exact H2).
  assert (P3 : 0 < Rabs e3) by lra.
  set (a := Rabs (e3 / e1)). set (b := Rabs (e4 / (e1 * e2))).
  assert (Ea : a = Rabs e3 / Rabs e1)
    by (unfold a, Rdiv; now rewrite Rabs_mult, Rabs_inv).
  assert (Eb : b = Rabs e4 / (Rabs e1 * Rabs e2))
    by (unfold b, Rdiv; now rewrite Rabs_mult, Rabs_inv, Rabs_mult).
  assert (Ha : 4 / 3 < a).
  { rewrite Ea. apply (Rmult_lt_reg_r (Rabs e1)); [lra |].
    replace (Rabs e3 / Rabs e1 * Rabs e1) with (Rabs e3) by (field; lra). lra. }
  (* (38)'s second inequality in a and b *)
  assert (Hb : a / (2 * (3 * a - 4)) < b).
  { assert (E : Rabs e2 / (2 * (3 / Rabs e1 - 4 / Rabs e3))
              = Rabs e1 * Rabs e2 * (a / (2 * (3 * a - 4)))).
    { rewrite Ea. field. repeat split; lra. }
    rewrite E in C2. rewrite Eb.
    apply (Rmult_lt_reg_l (Rabs e1 * Rabs e2)); [nra |].
    replace (Rabs e1 * Rabs e2 * (Rabs e4 / (Rabs e1 * Rabs e2))) with (Rabs e4)
      by (field; lra). lra. }
  split; [exact Ha |].
  unfold zmin. rewrite <- pow2_abs. fold a.
  set (s := sqrt (a ^ 2 - 16 / 9)).
  assert (Hs0 : 0 <= s) by apply sqrt_pos.
  assert (Hs2 : s ^ 2 = a ^ 2 - 16 / 9) by (unfold s; rewrite pow2_sqrt; nra).
  assert (H3s : 3 * a - 8 <= 3 * s).
  { destruct (Rle_lt_dec (3 * a - 8) 0); [lra |].
    apply Rsqr_incr_0_var; [rewrite !Rsqr_pow2; nra | lra]. }
  (* zmin = a / (3 (a + s)) <= a / (6 a - 8) *)
  assert (Hz : 3 / 16 * (a ^ 2 - a * s) * (2 * (3 * a - 4)) <= a).
  { assert (E : (a - s) * (a + s) = 16 / 9) by nra.
    assert (0 < a + s) by lra.
    assert (0 <= a) by lra.
    nra. }
  assert (0 < 2 * (3 * a - 4)) by lra.
  apply (Rle_lt_trans _ (a / (2 * (3 * a - 4)))); [| exact Hb].
  apply (Rmult_le_reg_r (2 * (3 * a - 4))); [lra |].
  replace (a / (2 * (3 * a - 4)) * (2 * (3 * a - 4))) with a by (field; lra). lra.
Qed.

Corollary cond38_transverse e1 e2 e3 e4 mu : e1 <> 0 -> e2 <> 0 -> e3 <> 0 -> e4 <> 0 ->
  cond38 e1 e2 e3 e4 -> forall a1 a2 eta, det_Hg_bar e1 e2 e3 e4 mu a1 a2 eta <> 0.
Proof.
  intros H1 H2 H3 H4 H38.
  apply transverse_all_eta_iff_region; [assumption .. |]. now apply cond38_region.
Qed.

(* --- (38) is not necessary: the paper's Section V set (e1, e2, e3) = (0.15, 2, 0.8) with
   e4 lowered from 0.64 to 0.06. (38) asks |e4| > 2 / (2 (20 - 5)) = 1/15; the region asks
   |e4| > 0.3 zmin (16/3) ~ 0.0508. So e4 = 0.06 is transverse, by the theorem. --- *)
Definition e1_cx := 15 / 100.
Definition e2_cx := 2.
Definition e3_cx := 8 / 10.
Definition e4_cx := 6 / 100.

Theorem cond38_fails_cx : ~ cond38 e1_cx e2_cx e3_cx e4_cx.
Proof.
  unfold cond38, e1_cx, e2_cx, e3_cx, e4_cx. intros [_ [H _]].
  rewrite !Rabs_pos_eq in H by lra.
  replace (2 / (2 * (3 / (15 / 100) - 4 / (8 / 10)))) with (1 / 15) in H by field. lra.
Qed.

(* Through the polynomial form of the region (region_poly): x = 16/3, z = 1/5, and
   16 z^2 + x^2 = 29.08... < 6 x^2 |z| = 34.13..., a rational inequality lra decides. *)
Lemma region_cx : region (e3_cx / e1_cx) (e4_cx / (e1_cx * e2_cx)).
Proof.
  apply region_poly. unfold e1_cx, e2_cx, e3_cx, e4_cx.
  replace (8 / 10 / (15 / 100)) with (16 / 3) by field.
  replace (6 / 100 / (15 / 100 * 2)) with (1 / 5) by field.
  rewrite !Rabs_pos_eq by lra. split; [lra | right; lra].
Qed.

Theorem cond38_not_necessary : ~ cond38 e1_cx e2_cx e3_cx e4_cx /\
  forall mu a1 a2 eta, det_Hg_bar e1_cx e2_cx e3_cx e4_cx mu a1 a2 eta <> 0.
Proof.
  split; [exact cond38_fails_cx |].
  intros mu a1 a2 eta.
  assert (H1 : e1_cx <> 0) by (unfold e1_cx; lra).
  assert (H2 : e2_cx <> 0) by (unfold e2_cx; lra).
  assert (H3 : e3_cx <> 0) by (unfold e3_cx; lra).
  assert (H4 : e4_cx <> 0) by (unfold e4_cx; lra).
  now apply (proj2 (transverse_all_eta_iff_region e1_cx e2_cx e3_cx e4_cx mu H1 H2 H3 H4)
               region_cx).
Qed.

(* The Section V set itself, (0.15, 2, 0.8, 0.64) and (e1, e3) negated (the sign switch),
   satisfies (38), so it is transverse for every eta_bar in R, not only the certified
   [-1, 1], with det H_g_bar > 0 (e1 e2 e3 e4 > 0 in both signs). *)
Theorem paper_set_transverse mu sg : sg = 1 \/ sg = -1 ->
  forall a1 a2 eta,
  0 < det_Hg_bar (sg * (15 / 100)) 2 (sg * (8 / 10)) (64 / 100) mu a1 a2 eta.
Proof.
  intros Hsg a1 a2 eta.
  assert (H1 : sg * (15 / 100) <> 0) by (destruct Hsg; subst; lra).
  assert (H3 : sg * (8 / 10) <> 0) by (destruct Hsg; subst; lra).
  apply det_Hg_bar_pos; [exact H1 | lra | | destruct Hsg; subst; lra].
  apply cond38_region; [exact H1 | lra |].
  assert (Hs : Rabs sg = 1)
    by (destruct Hsg; subst; [apply Rabs_R1 | rewrite Rabs_left; lra]).
  unfold cond38. rewrite !Rabs_mult, Hs, !Rmult_1_l, !Rabs_pos_eq by lra.
  replace (2 / (2 * (3 / (15 / 100) - 4 / (8 / 10)))) with (1 / 15) by field.
  lra.
Qed.
