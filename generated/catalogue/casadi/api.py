"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.

The named functions of flexjac.casadi_function (derive/planar/casadi_api.py), rebuilt on the
installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:
each calls its flat function (and, deciding a path, the flat function and the lever again)
through the stages below, which hold only what the named function adds (shapes, names, the
path code and its branches).

Functions (operations = CasADi instructions):
  flexjac_catalogue_api_pinned_estimate_outputs             103 operations
  flexjac_catalogue_api_pinned_flexion_jacobian_choose      247 operations
  flexjac_catalogue_api_pinned_flexion_jacobian_outputs     63 operations
  flexjac_catalogue_api_pinned_forward_port_force_outputs   12 operations
  flexjac_catalogue_api_pinned_predict_outputs              14 operations
  flexjac_catalogue_api_clamped_estimate_outputs            102 operations
  flexjac_catalogue_api_clamped_flexion_jacobian_choose     234 operations
  flexjac_catalogue_api_clamped_flexion_jacobian_outputs    63 operations
  flexjac_catalogue_api_clamped_forward_port_force_outputs  12 operations
  flexjac_catalogue_api_clamped_predict_outputs             14 operations
  flexjac_catalogue_api_lever_jacobian_outputs              8 operations
  flexjac_catalogue_api_motion_error_outputs                4 operations
"""

# ruff: noqa

NAMES = (
    'flexjac_catalogue_api_pinned_estimate_outputs',
    'flexjac_catalogue_api_pinned_flexion_jacobian_choose',
    'flexjac_catalogue_api_pinned_flexion_jacobian_outputs',
    'flexjac_catalogue_api_pinned_forward_port_force_outputs',
    'flexjac_catalogue_api_pinned_predict_outputs',
    'flexjac_catalogue_api_clamped_estimate_outputs',
    'flexjac_catalogue_api_clamped_flexion_jacobian_choose',
    'flexjac_catalogue_api_clamped_flexion_jacobian_outputs',
    'flexjac_catalogue_api_clamped_forward_port_force_outputs',
    'flexjac_catalogue_api_clamped_predict_outputs',
    'flexjac_catalogue_api_lever_jacobian_outputs',
    'flexjac_catalogue_api_motion_error_outputs',
)


def _build_flexjac_catalogue_api_pinned_estimate_outputs():
    """flexjac_catalogue_api_pinned_estimate_outputs: 103 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    v14 = ca.SX(0.0)
    v15 = i2[0]
    v16 = v14 < v15
    v17 = ca.fabs(v15)
    v18 = ca.SX(float("inf"))
    v19 = v17 < v18
    v20 = ca.SX(1.0)
    v21 = v19 == v20
    v22 = ca.logic_and(v16, v21)
    v23 = ca.logic_not(v22)
    v24 = ca.SX(-2.0)
    v25 = ca.if_else(v23, v24, 0)
    v26 = i0[0]
    v27 = ca.fabs(v26)
    v28 = v27 < v18
    v29 = ca.logic_and(v20, v28)
    v30 = i0[1]
    v31 = ca.fabs(v30)
    v32 = v31 < v18
    v33 = ca.logic_and(v29, v32)
    v34 = i0[2]
    v35 = ca.fabs(v34)
    v36 = v35 < v18
    v37 = ca.logic_and(v33, v36)
    v38 = i1[0]
    v39 = ca.fabs(v38)
    v40 = v39 < v18
    v41 = ca.logic_and(v37, v40)
    v42 = i1[1]
    v43 = ca.fabs(v42)
    v44 = v43 < v18
    v45 = ca.logic_and(v41, v44)
    v46 = i1[2]
    v47 = ca.fabs(v46)
    v48 = v47 < v18
    v49 = ca.logic_and(v45, v48)
    v50 = v49 != v20
    v51 = ca.SX(-4.0)
    v52 = ca.if_else(v50, v51, 0)
    v53 = ca.logic_not(v50)
    v54 = v38 - v26
    v55 = v42 - v30
    v56 = ca.hypot(v54, v55)
    v57 = ca.SX(1e-12)
    v58 = v57 * v15
    v59 = v56 <= v58
    v60 = ca.SX(-5.0)
    v61 = ca.if_else(v59, v60, 0)
    v62 = ca.if_else(v53, v61, 0)
    v63 = v52 + v62
    v64 = ca.if_else(v22, v63, 0)
    v65 = v25 + v64
    v66 = v65 != v14
    v67 = ca.if_else(v66, v65, 0)
    v68 = ca.logic_not(v66)
    v69 = ca.fabs(v12)
    v70 = v69 < v18
    v71 = v70 == v20
    v72 = ca.logic_and(v20, v71)
    v73 = i5[0]
    v74 = ca.fabs(v12)
    v75 = v73 < v74
    v76 = ca.logic_and(v72, v75)
    v77 = ca.logic_not(v76)
    v78 = ca.if_else(v77, v20, 0)
    v79 = ca.fabs(v0)
    v80 = v79 < v18
    v81 = v80 == v20
    v82 = ca.logic_and(v20, v81)
    v83 = v0 * v74
    v84 = v14 < v83
    v85 = ca.logic_and(v82, v84)
    v86 = v15 - v0
    v87 = v86 * v74
    v88 = v14 < v87
    v89 = ca.logic_and(v85, v88)
    v90 = ca.logic_not(v89)
    v91 = ca.SX(2.0)
    v92 = ca.if_else(v90, v91, 0)
    v93 = ca.if_else(v76, v92, 0)
    v94 = v78 + v93
    v95 = v94 == v14
    v96 = ca.logic_not(v95)
    v97 = ca.SX(3.0)
    v98 = v97 + v94
    v99 = ca.if_else(v96, v98, 0)
    v100 = ca.if_else(v68, v99, 0)
    v101 = v67 + v100
    return ca.Function('flexjac_catalogue_api_pinned_estimate_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6, v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v101)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6'])


def _build_flexjac_catalogue_api_pinned_flexion_jacobian_choose():
    """flexjac_catalogue_api_pinned_flexion_jacobian_choose: 247 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    i5 = ca.SX.sym('i5', 2, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 11, 1)
    v0 = ca.SX(0.0)
    v1 = i2[0]
    v2 = v0 < v1
    v3 = ca.fabs(v1)
    v4 = ca.SX(float("inf"))
    v5 = v3 < v4
    v6 = ca.SX(1.0)
    v7 = v5 == v6
    v8 = ca.logic_and(v2, v7)
    v9 = ca.logic_not(v8)
    v10 = ca.SX(-2.0)
    v11 = ca.if_else(v9, v10, 0)
    v12 = i0[0]
    v13 = ca.fabs(v12)
    v14 = v13 < v4
    v15 = ca.logic_and(v6, v14)
    v16 = i0[1]
    v17 = ca.fabs(v16)
    v18 = v17 < v4
    v19 = ca.logic_and(v15, v18)
    v20 = i0[2]
    v21 = ca.fabs(v20)
    v22 = v21 < v4
    v23 = ca.logic_and(v19, v22)
    v24 = i1[0]
    v25 = ca.fabs(v24)
    v26 = v25 < v4
    v27 = ca.logic_and(v23, v26)
    v28 = i1[1]
    v29 = ca.fabs(v28)
    v30 = v29 < v4
    v31 = ca.logic_and(v27, v30)
    v32 = i1[2]
    v33 = ca.fabs(v32)
    v34 = v33 < v4
    v35 = ca.logic_and(v31, v34)
    v36 = v35 != v6
    v37 = ca.SX(-4.0)
    v38 = ca.if_else(v36, v37, 0)
    v39 = ca.logic_not(v36)
    v40 = v24 - v12
    v41 = v28 - v16
    v42 = ca.hypot(v40, v41)
    v43 = ca.SX(1e-12)
    v44 = v43 * v1
    v45 = v42 <= v44
    v46 = ca.SX(-5.0)
    v47 = ca.if_else(v45, v46, 0)
    v48 = ca.if_else(v39, v47, 0)
    v49 = v38 + v48
    v50 = ca.if_else(v8, v49, 0)
    v51 = v11 + v50
    v52 = v51 != v0
    v53 = ca.if_else(v52, v51, 0)
    v54 = ca.logic_not(v52)
    v55 = i7[10]
    v56 = ca.fabs(v55)
    v57 = v56 < v4
    v58 = v57 == v6
    v59 = ca.logic_and(v6, v58)
    v60 = i6[0]
    v61 = ca.fabs(v55)
    v62 = v60 < v61
    v63 = ca.logic_and(v59, v62)
    v64 = ca.logic_not(v63)
    v65 = ca.if_else(v64, v6, 0)
    v66 = i7[4]
    v67 = ca.fabs(v66)
    v68 = v67 < v4
    v69 = v68 == v6
    v70 = ca.logic_and(v6, v69)
    v71 = v66 * v61
    v72 = v0 < v71
    v73 = ca.logic_and(v70, v72)
    v74 = v1 - v66
    v75 = v74 * v61
    v76 = v0 < v75
    v77 = ca.logic_and(v73, v76)
    v78 = ca.logic_not(v77)
    v79 = ca.SX(2.0)
    v80 = ca.if_else(v78, v79, 0)
    v81 = i7[0]
    v82 = ca.fabs(v81)
    v83 = v82 < v4
    v84 = ca.logic_and(v6, v83)
    v85 = i7[1]
    v86 = ca.fabs(v85)
    v87 = v86 < v4
    v88 = ca.logic_and(v84, v87)
    v89 = i7[2]
    v90 = ca.fabs(v89)
    v91 = v90 < v4
    v92 = ca.logic_and(v88, v91)
    v93 = i7[3]
    v94 = ca.fabs(v93)
    v95 = v94 < v4
    v96 = ca.logic_and(v92, v95)
    v97 = v96 != v6
    v98 = ca.SX(3.0)
    v99 = ca.if_else(v97, v98, 0)
    v100 = ca.if_else(v77, v99, 0)
    v101 = v80 + v100
    v102 = ca.if_else(v63, v101, 0)
    v103 = v65 + v102
    v104 = v103 == v0
    v105 = ca.logic_not(v104)
    v106 = i5[0]
    v107 = ca.fabs(v106)
    v108 = v107 < v4
    v109 = ca.logic_and(v6, v108)
    v110 = i5[1]
    v111 = ca.fabs(v110)
    v112 = v111 < v4
    v113 = ca.logic_and(v109, v112)
    v114 = v113 == v0
    v115 = v98 + v103
    v116 = ca.if_else(v114, v115, 0)
    v117 = ca.logic_not(v114)
    v118 = v106 - v12
    v119 = v118 * v118
    v120 = v110 - v16
    v121 = v120 * v120
    v122 = v119 + v121
    v123 = ca.sqrt(v122)
    v124 = v43 * v1
    v125 = v123 <= v124
    v126 = v125 == v6
    v127 = ca.SX(7.0)
    v128 = ca.if_else(v126, v127, 0)
    v129 = ca.logic_not(v126)
    v130 = v106 - v12
    v131 = v130 * v130
    v132 = v110 - v16
    v133 = v132 * v132
    v134 = v131 + v133
    v135 = ca.sqrt(v134)
    v136 = v1 / v135
    v137 = v6 - v136
    v138 = v1 * v131
    v139 = ca.SX(-1.5)
    v140 = ca.constpow(v134, v139)
    v141 = v138 * v140
    v142 = v137 + v141
    v143 = ca.fabs(v142)
    v144 = v143 < v4
    v145 = ca.logic_and(v6, v144)
    v146 = v1 * v140
    v147 = v146 * v130
    v148 = v147 * v132
    v149 = ca.fabs(v148)
    v150 = v149 < v4
    v151 = ca.logic_and(v145, v150)
    v152 = ca.fabs(v148)
    v153 = v152 < v4
    v154 = ca.logic_and(v151, v153)
    v155 = v6 - v136
    v156 = v1 * v133
    v157 = v156 * v140
    v158 = v155 + v157
    v159 = ca.fabs(v158)
    v160 = v159 < v4
    v161 = ca.logic_and(v154, v160)
    v162 = v161 == v0
    v163 = ca.SX(9.0)
    v164 = ca.if_else(v162, v163, 0)
    v165 = ca.logic_not(v162)
    v166 = ca.if_else(v165, v103, 0)
    v167 = v164 + v166
    v168 = ca.if_else(v129, v167, 0)
    v169 = v128 + v168
    v170 = ca.if_else(v117, v169, 0)
    v171 = v116 + v170
    v172 = ca.if_else(v105, v171, 0)
    v173 = ca.if_else(v54, v172, 0)
    v174 = v53 + v173
    v176 = v174 == v0
    v178 = v6 <= v174
    v179 = v174 <= v98
    v180 = ca.logic_and(v178, v179)
    v182 = ca.if_else(v176, v12, 0)
    v183 = ca.logic_not(v176)
    v184 = ca.SX(-0.25)
    v185 = ca.if_else(v183, v184, 0)
    v186 = v182 + v185
    v188 = ca.if_else(v176, v16, 0)
    v190 = ca.if_else(v176, v20, 0)
    v191 = ca.SX(-0.0131)
    v192 = ca.if_else(v183, v191, 0)
    v193 = v190 + v192
    v195 = ca.if_else(v176, v24, 0)
    v196 = ca.logic_not(v176)
    v197 = ca.SX(0.105)
    v198 = ca.if_else(v196, v197, 0)
    v199 = v195 + v198
    v201 = ca.if_else(v176, v28, 0)
    v202 = ca.SX(0.0039)
    v203 = ca.if_else(v196, v202, 0)
    v204 = v201 + v203
    v206 = ca.if_else(v176, v32, 0)
    v207 = ca.SX(0.0428)
    v208 = ca.if_else(v196, v207, 0)
    v209 = v206 + v208
    v211 = ca.if_else(v176, v1, 0)
    v212 = ca.logic_not(v176)
    v213 = ca.SX(0.355)
    v214 = ca.if_else(v212, v213, 0)
    v215 = v211 + v214
    v217 = i3[0]
    v219 = i4[0]
    v221 = i4[1]
    v223 = i4[2]
    v225 = i4[3]
    v227 = i4[4]
    v229 = i4[5]
    v231 = ca.if_else(v180, v12, 0)
    v232 = ca.logic_not(v180)
    v233 = ca.if_else(v232, v184, 0)
    v234 = v231 + v233
    v236 = ca.if_else(v180, v16, 0)
    v238 = ca.if_else(v180, v106, 0)
    v240 = ca.if_else(v180, v110, 0)
    v242 = ca.if_else(v180, v1, 0)
    v243 = ca.logic_not(v180)
    v244 = ca.if_else(v243, v213, 0)
    v245 = v242 + v244
    return ca.Function('flexjac_catalogue_api_pinned_flexion_jacobian_choose', [i0, i1, i2, i3, i4, i5, i6, i7], [ca.vertcat(v174), ca.vertcat(v176), ca.vertcat(v180), ca.vertcat(v186, v188, v193), ca.vertcat(v199, v204, v209), ca.vertcat(v215), ca.vertcat(v217), ca.vertcat(v219, v221, v223, v225, v227, v229), ca.vertcat(v234, v236), ca.vertcat(v238, v240), ca.vertcat(v245)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10'])


def _build_flexjac_catalogue_api_pinned_flexion_jacobian_outputs():
    """flexjac_catalogue_api_pinned_flexion_jacobian_outputs: 63 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    i5 = ca.SX.sym('i5', 2, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 11, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 1, 1)
    i10 = ca.SX.sym('i10', 1, 1)
    i11 = ca.SX.sym('i11', 11, 1)
    i12 = ca.SX.sym('i12', 4, 1)
    v0 = i9[0]
    v1 = i11[0]
    v2 = ca.if_else(v0, v1, 0)
    v3 = ca.logic_not(v0)
    v4 = i10[0]
    v5 = i12[0]
    v6 = ca.if_else(v4, v5, 0)
    v7 = ca.logic_not(v4)
    v8 = ca.SX(float("nan"))
    v9 = ca.if_else(v7, v8, 0)
    v10 = v6 + v9
    v11 = ca.if_else(v3, v10, 0)
    v12 = v2 + v11
    v14 = i11[2]
    v15 = ca.if_else(v0, v14, 0)
    v16 = ca.logic_not(v0)
    v17 = i12[2]
    v18 = ca.if_else(v4, v17, 0)
    v19 = ca.logic_not(v4)
    v20 = ca.if_else(v19, v8, 0)
    v21 = v18 + v20
    v22 = ca.if_else(v16, v21, 0)
    v23 = v15 + v22
    v25 = i11[1]
    v26 = ca.if_else(v0, v25, 0)
    v27 = ca.logic_not(v0)
    v28 = i12[1]
    v29 = ca.if_else(v4, v28, 0)
    v30 = ca.logic_not(v4)
    v31 = ca.if_else(v30, v8, 0)
    v32 = v29 + v31
    v33 = ca.if_else(v27, v32, 0)
    v34 = v26 + v33
    v36 = i11[3]
    v37 = ca.if_else(v0, v36, 0)
    v38 = ca.logic_not(v0)
    v39 = i12[3]
    v40 = ca.if_else(v4, v39, 0)
    v41 = ca.logic_not(v4)
    v42 = ca.if_else(v41, v8, 0)
    v43 = v40 + v42
    v44 = ca.if_else(v38, v43, 0)
    v45 = v37 + v44
    v47 = i7[4]
    v49 = i7[5]
    v51 = i7[6]
    v53 = i7[7]
    v55 = i7[8]
    v57 = i7[9]
    v59 = i7[10]
    v61 = i8[0]
    return ca.Function('flexjac_catalogue_api_pinned_flexion_jacobian_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11, i12], [ca.reshape(ca.vertcat(v12, v23, v34, v45), 2, 2), ca.vertcat(v47), ca.vertcat(v49), ca.vertcat(v51), ca.vertcat(v53, v55), ca.vertcat(v57), ca.vertcat(v59), ca.vertcat(v61)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10', 'i11', 'i12'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7'])


def _build_flexjac_catalogue_api_pinned_forward_port_force_outputs():
    """flexjac_catalogue_api_pinned_forward_port_force_outputs: 12 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 6, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    return ca.Function('flexjac_catalogue_api_pinned_forward_port_force_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4'])


def _build_flexjac_catalogue_api_pinned_predict_outputs():
    """flexjac_catalogue_api_pinned_predict_outputs: 14 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    return ca.Function('flexjac_catalogue_api_pinned_predict_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


def _build_flexjac_catalogue_api_clamped_estimate_outputs():
    """flexjac_catalogue_api_clamped_estimate_outputs: 102 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    v14 = ca.SX(0.0)
    v15 = i2[0]
    v16 = v14 < v15
    v17 = ca.fabs(v15)
    v18 = ca.SX(float("inf"))
    v19 = v17 < v18
    v20 = ca.SX(1.0)
    v21 = v19 == v20
    v22 = ca.logic_and(v16, v21)
    v23 = ca.logic_not(v22)
    v24 = ca.SX(-2.0)
    v25 = ca.if_else(v23, v24, 0)
    v26 = i0[0]
    v27 = ca.fabs(v26)
    v28 = v27 < v18
    v29 = ca.logic_and(v20, v28)
    v30 = i0[1]
    v31 = ca.fabs(v30)
    v32 = v31 < v18
    v33 = ca.logic_and(v29, v32)
    v34 = i0[2]
    v35 = ca.fabs(v34)
    v36 = v35 < v18
    v37 = ca.logic_and(v33, v36)
    v38 = i1[0]
    v39 = ca.fabs(v38)
    v40 = v39 < v18
    v41 = ca.logic_and(v37, v40)
    v42 = i1[1]
    v43 = ca.fabs(v42)
    v44 = v43 < v18
    v45 = ca.logic_and(v41, v44)
    v46 = i1[2]
    v47 = ca.fabs(v46)
    v48 = v47 < v18
    v49 = ca.logic_and(v45, v48)
    v50 = v49 != v20
    v51 = ca.SX(-4.0)
    v52 = ca.if_else(v50, v51, 0)
    v53 = ca.logic_not(v50)
    v54 = v38 - v26
    v55 = v42 - v30
    v56 = ca.hypot(v54, v55)
    v57 = ca.SX(1e-12)
    v58 = v57 * v15
    v59 = v56 <= v58
    v60 = ca.SX(-5.0)
    v61 = ca.if_else(v59, v60, 0)
    v62 = ca.if_else(v53, v61, 0)
    v63 = v52 + v62
    v64 = ca.if_else(v22, v63, 0)
    v65 = v25 + v64
    v66 = v65 != v14
    v67 = ca.if_else(v66, v65, 0)
    v68 = ca.logic_not(v66)
    v69 = ca.fabs(v12)
    v70 = v69 < v18
    v71 = v70 == v20
    v72 = ca.logic_and(v20, v71)
    v73 = ca.fabs(v12)
    v74 = v14 < v73
    v75 = ca.logic_and(v72, v74)
    v76 = ca.logic_not(v75)
    v77 = ca.if_else(v76, v20, 0)
    v78 = ca.fabs(v0)
    v79 = v78 < v18
    v80 = v79 == v20
    v81 = ca.logic_and(v20, v80)
    v82 = v0 * v73
    v83 = v14 < v82
    v84 = ca.logic_and(v81, v83)
    v85 = v15 - v0
    v86 = v85 * v73
    v87 = v14 < v86
    v88 = ca.logic_and(v84, v87)
    v89 = ca.logic_not(v88)
    v90 = ca.SX(2.0)
    v91 = ca.if_else(v89, v90, 0)
    v92 = ca.if_else(v75, v91, 0)
    v93 = v77 + v92
    v94 = v93 == v14
    v95 = ca.logic_not(v94)
    v96 = ca.SX(3.0)
    v97 = v96 + v93
    v98 = ca.if_else(v95, v97, 0)
    v99 = ca.if_else(v68, v98, 0)
    v100 = v67 + v99
    return ca.Function('flexjac_catalogue_api_clamped_estimate_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6, v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v100)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6'])


def _build_flexjac_catalogue_api_clamped_flexion_jacobian_choose():
    """flexjac_catalogue_api_clamped_flexion_jacobian_choose: 234 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 11, 1)
    v0 = ca.SX(0.0)
    v1 = i2[0]
    v2 = v0 < v1
    v3 = ca.fabs(v1)
    v4 = ca.SX(float("inf"))
    v5 = v3 < v4
    v6 = ca.SX(1.0)
    v7 = v5 == v6
    v8 = ca.logic_and(v2, v7)
    v9 = ca.logic_not(v8)
    v10 = ca.SX(-2.0)
    v11 = ca.if_else(v9, v10, 0)
    v12 = i0[0]
    v13 = ca.fabs(v12)
    v14 = v13 < v4
    v15 = ca.logic_and(v6, v14)
    v16 = i0[1]
    v17 = ca.fabs(v16)
    v18 = v17 < v4
    v19 = ca.logic_and(v15, v18)
    v20 = i0[2]
    v21 = ca.fabs(v20)
    v22 = v21 < v4
    v23 = ca.logic_and(v19, v22)
    v24 = i1[0]
    v25 = ca.fabs(v24)
    v26 = v25 < v4
    v27 = ca.logic_and(v23, v26)
    v28 = i1[1]
    v29 = ca.fabs(v28)
    v30 = v29 < v4
    v31 = ca.logic_and(v27, v30)
    v32 = i1[2]
    v33 = ca.fabs(v32)
    v34 = v33 < v4
    v35 = ca.logic_and(v31, v34)
    v36 = v35 != v6
    v37 = ca.SX(-4.0)
    v38 = ca.if_else(v36, v37, 0)
    v39 = ca.logic_not(v36)
    v40 = v24 - v12
    v41 = v28 - v16
    v42 = ca.hypot(v40, v41)
    v43 = ca.SX(1e-12)
    v44 = v43 * v1
    v45 = v42 <= v44
    v46 = ca.SX(-5.0)
    v47 = ca.if_else(v45, v46, 0)
    v48 = ca.if_else(v39, v47, 0)
    v49 = v38 + v48
    v50 = ca.if_else(v8, v49, 0)
    v51 = v11 + v50
    v52 = v51 != v0
    v53 = ca.if_else(v52, v51, 0)
    v54 = ca.logic_not(v52)
    v55 = i6[4]
    v56 = ca.fabs(v55)
    v57 = v56 < v4
    v58 = v57 == v6
    v59 = ca.logic_and(v6, v58)
    v60 = v0 < v55
    v61 = ca.logic_and(v59, v60)
    v62 = v1 - v55
    v63 = v0 < v62
    v64 = ca.logic_and(v61, v63)
    v65 = ca.logic_not(v64)
    v66 = ca.SX(2.0)
    v67 = ca.if_else(v65, v66, 0)
    v68 = i6[0]
    v69 = ca.fabs(v68)
    v70 = v69 < v4
    v71 = ca.logic_and(v6, v70)
    v72 = i6[1]
    v73 = ca.fabs(v72)
    v74 = v73 < v4
    v75 = ca.logic_and(v71, v74)
    v76 = i6[2]
    v77 = ca.fabs(v76)
    v78 = v77 < v4
    v79 = ca.logic_and(v75, v78)
    v80 = i6[3]
    v81 = ca.fabs(v80)
    v82 = v81 < v4
    v83 = ca.logic_and(v79, v82)
    v84 = v83 != v6
    v85 = ca.SX(3.0)
    v86 = ca.if_else(v84, v85, 0)
    v87 = ca.if_else(v64, v86, 0)
    v88 = v67 + v87
    v89 = v88 == v0
    v90 = ca.logic_not(v89)
    v91 = i3[0]
    v92 = ca.fabs(v91)
    v93 = v92 < v4
    v94 = ca.logic_and(v6, v93)
    v95 = i3[1]
    v96 = ca.fabs(v95)
    v97 = v96 < v4
    v98 = ca.logic_and(v94, v97)
    v99 = v98 == v0
    v100 = v85 + v88
    v101 = ca.if_else(v99, v100, 0)
    v102 = ca.logic_not(v99)
    v103 = v91 - v12
    v104 = v103 * v103
    v105 = v95 - v16
    v106 = v105 * v105
    v107 = v104 + v106
    v108 = ca.sqrt(v107)
    v109 = v43 * v1
    v110 = v108 <= v109
    v111 = v110 == v6
    v112 = ca.SX(7.0)
    v113 = ca.if_else(v111, v112, 0)
    v114 = ca.logic_not(v111)
    v115 = v91 - v12
    v116 = v115 * v115
    v117 = v95 - v16
    v118 = v117 * v117
    v119 = v116 + v118
    v120 = ca.sqrt(v119)
    v121 = v1 / v120
    v122 = v6 - v121
    v123 = v1 * v116
    v124 = ca.SX(-1.5)
    v125 = ca.constpow(v119, v124)
    v126 = v123 * v125
    v127 = v122 + v126
    v128 = ca.fabs(v127)
    v129 = v128 < v4
    v130 = ca.logic_and(v6, v129)
    v131 = v1 * v125
    v132 = v131 * v115
    v133 = v132 * v117
    v134 = ca.fabs(v133)
    v135 = v134 < v4
    v136 = ca.logic_and(v130, v135)
    v137 = ca.fabs(v133)
    v138 = v137 < v4
    v139 = ca.logic_and(v136, v138)
    v140 = v6 - v121
    v141 = v1 * v118
    v142 = v141 * v125
    v143 = v140 + v142
    v144 = ca.fabs(v143)
    v145 = v144 < v4
    v146 = ca.logic_and(v139, v145)
    v147 = v146 == v0
    v148 = ca.SX(9.0)
    v149 = ca.if_else(v147, v148, 0)
    v150 = ca.logic_not(v147)
    v151 = ca.if_else(v150, v88, 0)
    v152 = v149 + v151
    v153 = ca.if_else(v114, v152, 0)
    v154 = v113 + v153
    v155 = ca.if_else(v102, v154, 0)
    v156 = v101 + v155
    v157 = ca.if_else(v90, v156, 0)
    v158 = ca.if_else(v54, v157, 0)
    v159 = v53 + v158
    v161 = v159 == v0
    v163 = v6 <= v159
    v164 = v159 <= v85
    v165 = ca.logic_and(v163, v164)
    v167 = ca.if_else(v161, v12, 0)
    v168 = ca.logic_not(v161)
    v169 = ca.SX(-0.25)
    v170 = ca.if_else(v168, v169, 0)
    v171 = v167 + v170
    v173 = ca.if_else(v161, v16, 0)
    v175 = ca.if_else(v161, v20, 0)
    v176 = ca.SX(-0.0131)
    v177 = ca.if_else(v168, v176, 0)
    v178 = v175 + v177
    v180 = ca.if_else(v161, v24, 0)
    v181 = ca.logic_not(v161)
    v182 = ca.SX(0.105)
    v183 = ca.if_else(v181, v182, 0)
    v184 = v180 + v183
    v186 = ca.if_else(v161, v28, 0)
    v187 = ca.SX(0.0039)
    v188 = ca.if_else(v181, v187, 0)
    v189 = v186 + v188
    v191 = ca.if_else(v161, v32, 0)
    v192 = ca.SX(0.0428)
    v193 = ca.if_else(v181, v192, 0)
    v194 = v191 + v193
    v196 = ca.if_else(v161, v1, 0)
    v197 = ca.logic_not(v161)
    v198 = ca.SX(0.355)
    v199 = ca.if_else(v197, v198, 0)
    v200 = v196 + v199
    v204 = i4[0]
    v206 = i5[0]
    v208 = i5[1]
    v210 = i5[2]
    v212 = i5[3]
    v214 = i5[4]
    v216 = i5[5]
    v218 = ca.if_else(v165, v12, 0)
    v219 = ca.logic_not(v165)
    v220 = ca.if_else(v219, v169, 0)
    v221 = v218 + v220
    v223 = ca.if_else(v165, v16, 0)
    v225 = ca.if_else(v165, v91, 0)
    v227 = ca.if_else(v165, v95, 0)
    v229 = ca.if_else(v165, v1, 0)
    v230 = ca.logic_not(v165)
    v231 = ca.if_else(v230, v198, 0)
    v232 = v229 + v231
    return ca.Function('flexjac_catalogue_api_clamped_flexion_jacobian_choose', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v159), ca.vertcat(v161), ca.vertcat(v165), ca.vertcat(v171, v173, v178), ca.vertcat(v184, v189, v194), ca.vertcat(v200), ca.vertcat(v91, v95), ca.vertcat(v204), ca.vertcat(v206, v208, v210, v212, v214, v216), ca.vertcat(v221, v223), ca.vertcat(v225, v227), ca.vertcat(v232)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11'])


def _build_flexjac_catalogue_api_clamped_flexion_jacobian_outputs():
    """flexjac_catalogue_api_clamped_flexion_jacobian_outputs: 63 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 11, 1)
    i7 = ca.SX.sym('i7', 1, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 1, 1)
    i10 = ca.SX.sym('i10', 11, 1)
    i11 = ca.SX.sym('i11', 4, 1)
    v0 = i8[0]
    v1 = i10[0]
    v2 = ca.if_else(v0, v1, 0)
    v3 = ca.logic_not(v0)
    v4 = i9[0]
    v5 = i11[0]
    v6 = ca.if_else(v4, v5, 0)
    v7 = ca.logic_not(v4)
    v8 = ca.SX(float("nan"))
    v9 = ca.if_else(v7, v8, 0)
    v10 = v6 + v9
    v11 = ca.if_else(v3, v10, 0)
    v12 = v2 + v11
    v14 = i10[2]
    v15 = ca.if_else(v0, v14, 0)
    v16 = ca.logic_not(v0)
    v17 = i11[2]
    v18 = ca.if_else(v4, v17, 0)
    v19 = ca.logic_not(v4)
    v20 = ca.if_else(v19, v8, 0)
    v21 = v18 + v20
    v22 = ca.if_else(v16, v21, 0)
    v23 = v15 + v22
    v25 = i10[1]
    v26 = ca.if_else(v0, v25, 0)
    v27 = ca.logic_not(v0)
    v28 = i11[1]
    v29 = ca.if_else(v4, v28, 0)
    v30 = ca.logic_not(v4)
    v31 = ca.if_else(v30, v8, 0)
    v32 = v29 + v31
    v33 = ca.if_else(v27, v32, 0)
    v34 = v26 + v33
    v36 = i10[3]
    v37 = ca.if_else(v0, v36, 0)
    v38 = ca.logic_not(v0)
    v39 = i11[3]
    v40 = ca.if_else(v4, v39, 0)
    v41 = ca.logic_not(v4)
    v42 = ca.if_else(v41, v8, 0)
    v43 = v40 + v42
    v44 = ca.if_else(v38, v43, 0)
    v45 = v37 + v44
    v47 = i6[4]
    v49 = i6[5]
    v51 = i6[6]
    v53 = i6[7]
    v55 = i6[8]
    v57 = i6[9]
    v59 = i6[10]
    v61 = i7[0]
    return ca.Function('flexjac_catalogue_api_clamped_flexion_jacobian_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11], [ca.reshape(ca.vertcat(v12, v23, v34, v45), 2, 2), ca.vertcat(v47), ca.vertcat(v49), ca.vertcat(v51), ca.vertcat(v53, v55), ca.vertcat(v57), ca.vertcat(v59), ca.vertcat(v61)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10', 'i11'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7'])


def _build_flexjac_catalogue_api_clamped_forward_port_force_outputs():
    """flexjac_catalogue_api_clamped_forward_port_force_outputs: 12 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 6, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    return ca.Function('flexjac_catalogue_api_clamped_forward_port_force_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4'])


def _build_flexjac_catalogue_api_clamped_predict_outputs():
    """flexjac_catalogue_api_clamped_predict_outputs: 14 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    return ca.Function('flexjac_catalogue_api_clamped_predict_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


def _build_flexjac_catalogue_api_lever_jacobian_outputs():
    """flexjac_catalogue_api_lever_jacobian_outputs: 8 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 4, 1)
    v0 = i3[0]
    v2 = i3[2]
    v4 = i3[1]
    v6 = i3[3]
    return ca.Function('flexjac_catalogue_api_lever_jacobian_outputs', [i0, i1, i2, i3], [ca.reshape(ca.vertcat(v0, v2, v4, v6), 2, 2)], ['i0', 'i1', 'i2', 'i3'], ['o0'])


def _build_flexjac_catalogue_api_motion_error_outputs():
    """flexjac_catalogue_api_motion_error_outputs: 4 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 2)
    i1 = ca.SX.sym('i1', 2, 2)
    i2 = ca.SX.sym('i2', 2, 1)
    v0 = i2[0]
    v2 = i2[1]
    return ca.Function('flexjac_catalogue_api_motion_error_outputs', [i0, i1, i2], [ca.vertcat(v0), ca.vertcat(v2)], ['i0', 'i1', 'i2'], ['o0', 'o1'])


_BUILDERS = {
    'flexjac_catalogue_api_pinned_estimate_outputs': _build_flexjac_catalogue_api_pinned_estimate_outputs,
    'flexjac_catalogue_api_pinned_flexion_jacobian_choose': _build_flexjac_catalogue_api_pinned_flexion_jacobian_choose,
    'flexjac_catalogue_api_pinned_flexion_jacobian_outputs': _build_flexjac_catalogue_api_pinned_flexion_jacobian_outputs,
    'flexjac_catalogue_api_pinned_forward_port_force_outputs': _build_flexjac_catalogue_api_pinned_forward_port_force_outputs,
    'flexjac_catalogue_api_pinned_predict_outputs': _build_flexjac_catalogue_api_pinned_predict_outputs,
    'flexjac_catalogue_api_clamped_estimate_outputs': _build_flexjac_catalogue_api_clamped_estimate_outputs,
    'flexjac_catalogue_api_clamped_flexion_jacobian_choose': _build_flexjac_catalogue_api_clamped_flexion_jacobian_choose,
    'flexjac_catalogue_api_clamped_flexion_jacobian_outputs': _build_flexjac_catalogue_api_clamped_flexion_jacobian_outputs,
    'flexjac_catalogue_api_clamped_forward_port_force_outputs': _build_flexjac_catalogue_api_clamped_forward_port_force_outputs,
    'flexjac_catalogue_api_clamped_predict_outputs': _build_flexjac_catalogue_api_clamped_predict_outputs,
    'flexjac_catalogue_api_lever_jacobian_outputs': _build_flexjac_catalogue_api_lever_jacobian_outputs,
    'flexjac_catalogue_api_motion_error_outputs': _build_flexjac_catalogue_api_motion_error_outputs,
}


def _stage(name):
    """The casadi.Function called name, rebuilt on the installed CasADi."""
    try:
        builder = _BUILDERS[name]
    except KeyError:
        raise KeyError(f"no function {name!r} here; known: {NAMES}") from None
    return builder()


# The named functions, composed as derive/planar/casadi_api.py composes them: the flat
# function of functions.py (beside this file), the stages above, and for a function that
# decides a path the flat function and the lever again on the inputs the first stage chose.
RECIPES = {  # symbol: (flat, lever, inputs (name, rows, cols), flat inputs, output names)
    'flexjac_catalogue_api_pinned_estimate': ('flexjac_catalogue_pinned_estimate', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1), ('bending_tol', 1, 1)], 5, ('port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_pinned_flexion_jacobian': ('flexjac_catalogue_pinned_flexion_jacobian', 'flexjac_catalogue_lever_jacobian', [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1), ('port_hint', 2, 1), ('bending_tol', 1, 1)], 5, ('J', 'port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_pinned_forward_port_force': ('flexjac_catalogue_pinned_forward_port_force', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('force_over_ei', 1, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'residual_eq18')),
    'flexjac_catalogue_api_pinned_predict': ('flexjac_catalogue_pinned_predict', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('tip_force', 2, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'port_force_over_ei', 'residual')),
    'flexjac_catalogue_api_clamped_estimate': ('flexjac_catalogue_clamped_estimate', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('port_position', 2, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position_estimate', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_clamped_flexion_jacobian': ('flexjac_catalogue_clamped_flexion_jacobian', 'flexjac_catalogue_lever_jacobian', [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('port_position', 2, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('J', 'port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position_estimate', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_clamped_forward_port_force': ('flexjac_catalogue_clamped_forward_port_force', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('force_over_ei', 1, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'residual_eq18')),
    'flexjac_catalogue_api_clamped_predict': ('flexjac_catalogue_clamped_predict', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('tip_force', 2, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'port_force_over_ei', 'residual')),
    'flexjac_catalogue_api_lever_jacobian': ('flexjac_catalogue_lever_jacobian', None, [('wrist_position', 2, 1), ('port_position', 2, 1), ('length', 1, 1)], 3, ('J',)),
    'flexjac_catalogue_api_motion_error': ('flexjac_catalogue_motion_error', None, [('j_true', 2, 2), ('j_est', 2, 2)], 2, ('motion_error', 'det_j_est')),
}
_FLAT = []


def _flat(symbol):
    """A function of functions.py, rebuilt on the installed CasADi."""
    if not _FLAT:
        import importlib.util
        from pathlib import Path

        path = Path(__file__).with_name("functions.py")
        spec = importlib.util.spec_from_file_location(f"{__name__}_functions", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        _FLAT.append(module)
    return _FLAT[0].build(symbol)


def _flatten(m):
    """A named input as the flat function takes it (2x2 matrices row-major)."""
    return m[0, 0], m[0, 1], m[1, 0], m[1, 1]


def build(name):
    """The casadi.Function called name (a named function), rebuilt on the installed CasADi."""
    import casadi as ca

    try:
        flat, lever, inputs, n_flat, names_out = RECIPES[name]
    except KeyError:
        raise KeyError(f"no function {name!r} here; known: {sorted(RECIPES)}") from None
    ins = [ca.SX.sym(n, rows, cols) for n, rows, cols in inputs]
    f = _flat(flat)
    raw = f(*[ca.vertcat(*_flatten(m)) if m.size2() == 2 else m for m in ins[:n_flat]])
    args = [*ins, raw]
    if lever is not None:
        chosen = _stage(name + "_choose")(*args)
        args += [*chosen[:3], f(*chosen[3:3 + n_flat]), _flat(lever)(*chosen[3 + n_flat:])]
    outs = _stage(name + "_outputs")(*args)
    outs = outs if isinstance(outs, (list, tuple)) else [outs]
    return ca.Function(name, ins, list(outs), [n for n, _, _ in inputs], list(names_out))
