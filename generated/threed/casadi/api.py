"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.

The named 3-D functions of flexjac.casadi_function (derive/threed/casadi_api.py), rebuilt on
the installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:
each is a chain of the stages below (shapes, names, the decisions and their branches), each
feeding one flat function, as RECIPES at the end lists them.

Functions (operations = CasADi instructions):
  flexjac_threed_api_flexion_jacobian_3d_s0    53 operations
  flexjac_threed_api_flexion_jacobian_3d_s1    74 operations
  flexjac_threed_api_flexion_jacobian_3d_s2    534 operations
  flexjac_threed_api_flexion_jacobian_3d_s3    93 operations
  flexjac_threed_api_flexion_jacobian_3d_s4    30 operations
  flexjac_threed_api_flexion_jacobian_3d_s5    589 operations
  flexjac_threed_api_estimate_3d_s0            53 operations
  flexjac_threed_api_estimate_3d_s1            74 operations
  flexjac_threed_api_estimate_3d_s2            510 operations
  flexjac_threed_api_lever_jacobian_3d_s0      14 operations
  flexjac_threed_api_lever_jacobian_3d_s1      36 operations
  flexjac_threed_api_forward_port_force_3d_s0  24 operations
  flexjac_threed_api_forward_port_force_3d_s1  32 operations
  flexjac_threed_api_forward_tip_force_3d_s0   24 operations
  flexjac_threed_api_forward_tip_force_3d_s1   32 operations
"""

# ruff: noqa

NAMES = (
    'flexjac_threed_api_flexion_jacobian_3d_s0',
    'flexjac_threed_api_flexion_jacobian_3d_s1',
    'flexjac_threed_api_flexion_jacobian_3d_s2',
    'flexjac_threed_api_flexion_jacobian_3d_s3',
    'flexjac_threed_api_flexion_jacobian_3d_s4',
    'flexjac_threed_api_flexion_jacobian_3d_s5',
    'flexjac_threed_api_estimate_3d_s0',
    'flexjac_threed_api_estimate_3d_s1',
    'flexjac_threed_api_estimate_3d_s2',
    'flexjac_threed_api_lever_jacobian_3d_s0',
    'flexjac_threed_api_lever_jacobian_3d_s1',
    'flexjac_threed_api_forward_port_force_3d_s0',
    'flexjac_threed_api_forward_port_force_3d_s1',
    'flexjac_threed_api_forward_tip_force_3d_s0',
    'flexjac_threed_api_forward_tip_force_3d_s1',
)


def _build_flexjac_threed_api_flexion_jacobian_3d_s0():
    """flexjac_threed_api_flexion_jacobian_3d_s0: 53 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 3, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    v0 = i0[0]
    v2 = i0[1]
    v4 = i0[2]
    v6 = i0[3]
    v8 = i0[4]
    v10 = i0[5]
    v12 = i0[6]
    v14 = i1[0]
    v16 = i1[1]
    v18 = i1[2]
    v20 = i1[3]
    v22 = i1[4]
    v24 = i1[5]
    v26 = i1[6]
    v28 = i2[0]
    v30 = ca.SX(1.0)
    v31 = i4[0]
    v32 = ca.fabs(v31)
    v33 = ca.SX(float("inf"))
    v34 = v32 < v33
    v35 = ca.logic_and(v30, v34)
    v36 = i4[1]
    v37 = ca.fabs(v36)
    v38 = v37 < v33
    v39 = ca.logic_and(v35, v38)
    v40 = i4[2]
    v41 = ca.fabs(v40)
    v42 = v41 < v33
    v43 = ca.logic_and(v39, v42)
    v44 = ca.if_else(v43, v31, 0)
    v46 = ca.if_else(v43, v36, 0)
    v48 = ca.if_else(v43, v40, 0)
    v49 = ca.logic_not(v43)
    v50 = ca.if_else(v49, v30, 0)
    v51 = v48 + v50
    return ca.Function('flexjac_threed_api_flexion_jacobian_3d_s0', [i0, i1, i2, i3, i4, i5], [ca.vertcat(v0, v2, v4, v6, v8, v10, v12), ca.vertcat(v14, v16, v18, v20, v22, v24, v26), ca.vertcat(v28), ca.vertcat(v44, v46, v51)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0', 'o1', 'o2', 'o3'])


def _build_flexjac_threed_api_flexion_jacobian_3d_s1():
    """flexjac_threed_api_flexion_jacobian_3d_s1: 74 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 3, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 16, 1)
    v0 = i0[0]
    v2 = i0[1]
    v4 = i0[2]
    v6 = i0[3]
    v8 = i0[4]
    v10 = i0[5]
    v12 = i0[6]
    v14 = i1[0]
    v16 = i1[1]
    v18 = i1[2]
    v20 = i1[3]
    v22 = i1[4]
    v24 = i1[5]
    v26 = i1[6]
    v28 = i2[0]
    v30 = ca.SX(1.0)
    v31 = i4[0]
    v32 = ca.fabs(v31)
    v33 = ca.SX(float("inf"))
    v34 = v32 < v33
    v35 = ca.logic_and(v30, v34)
    v36 = i4[1]
    v37 = ca.fabs(v36)
    v38 = v37 < v33
    v39 = ca.logic_and(v35, v38)
    v40 = i4[2]
    v41 = ca.fabs(v40)
    v42 = v41 < v33
    v43 = ca.logic_and(v39, v42)
    v44 = ca.logic_not(v43)
    v45 = ca.SX(0.001)
    v46 = i6[15]
    v47 = v45 <= v46
    v48 = ca.logic_not(v47)
    v49 = ca.logic_and(v44, v48)
    v50 = ca.if_else(v49, v30, 0)
    v51 = ca.logic_not(v49)
    v52 = ca.fabs(v31)
    v53 = v52 < v33
    v54 = ca.logic_and(v30, v53)
    v55 = ca.fabs(v36)
    v56 = v55 < v33
    v57 = ca.logic_and(v54, v56)
    v58 = ca.fabs(v40)
    v59 = v58 < v33
    v60 = ca.logic_and(v57, v59)
    v61 = ca.if_else(v60, v31, 0)
    v62 = ca.if_else(v51, v61, 0)
    v63 = v50 + v62
    v65 = ca.if_else(v60, v36, 0)
    v66 = ca.if_else(v51, v65, 0)
    v68 = ca.if_else(v60, v40, 0)
    v69 = ca.logic_not(v60)
    v70 = ca.if_else(v69, v30, 0)
    v71 = v68 + v70
    v72 = ca.if_else(v51, v71, 0)
    return ca.Function('flexjac_threed_api_flexion_jacobian_3d_s1', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2, v4, v6, v8, v10, v12), ca.vertcat(v14, v16, v18, v20, v22, v24, v26), ca.vertcat(v28), ca.vertcat(v63, v66, v72)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3'])


def _build_flexjac_threed_api_flexion_jacobian_3d_s2():
    """flexjac_threed_api_flexion_jacobian_3d_s2: 534 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 3, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 16, 1)
    i7 = ca.SX.sym('i7', 67, 1)
    v0 = i2[0]
    v1 = ca.fabs(v0)
    v2 = ca.SX(float("inf"))
    v3 = v1 < v2
    v4 = ca.SX(0.0)
    v5 = v4 < v0
    v6 = ca.logic_and(v3, v5)
    v7 = ca.SX(1.0)
    v8 = i0[0]
    v9 = ca.fabs(v8)
    v10 = v9 < v2
    v11 = ca.logic_and(v7, v10)
    v12 = i0[1]
    v13 = ca.fabs(v12)
    v14 = v13 < v2
    v15 = ca.logic_and(v11, v14)
    v16 = i0[2]
    v17 = ca.fabs(v16)
    v18 = v17 < v2
    v19 = ca.logic_and(v15, v18)
    v20 = i0[3]
    v21 = ca.fabs(v20)
    v22 = v21 < v2
    v23 = ca.logic_and(v19, v22)
    v24 = i0[4]
    v25 = ca.fabs(v24)
    v26 = v25 < v2
    v27 = ca.logic_and(v23, v26)
    v28 = i0[5]
    v29 = ca.fabs(v28)
    v30 = v29 < v2
    v31 = ca.logic_and(v27, v30)
    v32 = i0[6]
    v33 = ca.fabs(v32)
    v34 = v33 < v2
    v35 = ca.logic_and(v31, v34)
    v36 = i1[0]
    v37 = ca.fabs(v36)
    v38 = v37 < v2
    v39 = ca.logic_and(v35, v38)
    v40 = i1[1]
    v41 = ca.fabs(v40)
    v42 = v41 < v2
    v43 = ca.logic_and(v39, v42)
    v44 = i1[2]
    v45 = ca.fabs(v44)
    v46 = v45 < v2
    v47 = ca.logic_and(v43, v46)
    v48 = i1[3]
    v49 = ca.fabs(v48)
    v50 = v49 < v2
    v51 = ca.logic_and(v47, v50)
    v52 = i1[4]
    v53 = ca.fabs(v52)
    v54 = v53 < v2
    v55 = ca.logic_and(v51, v54)
    v56 = i1[5]
    v57 = ca.fabs(v56)
    v58 = v57 < v2
    v59 = ca.logic_and(v55, v58)
    v60 = i1[6]
    v61 = ca.fabs(v60)
    v62 = v61 < v2
    v63 = ca.logic_and(v59, v62)
    v64 = ca.SX(1e-12)
    v65 = v64 * v0
    v66 = v65 * v65
    v67 = v36 - v8
    v68 = v67 * v67
    v69 = v40 - v12
    v70 = v69 * v69
    v71 = v68 + v70
    v72 = v44 - v16
    v73 = v72 * v72
    v74 = v71 + v73
    v75 = v66 < v74
    v76 = ca.SX(0.998001)
    v77 = v20 * v20
    v78 = v24 * v24
    v79 = v77 + v78
    v80 = v28 * v28
    v81 = v79 + v80
    v82 = v32 * v32
    v83 = v81 + v82
    v84 = v76 <= v83
    v85 = ca.SX(1.0020009999999997)
    v86 = v83 <= v85
    v87 = ca.logic_and(v84, v86)
    v88 = v48 * v48
    v89 = v52 * v52
    v90 = v88 + v89
    v91 = v56 * v56
    v92 = v90 + v91
    v93 = v60 * v60
    v94 = v92 + v93
    v95 = v76 <= v94
    v96 = v94 <= v85
    v97 = ca.logic_and(v95, v96)
    v98 = i4[0]
    v99 = ca.fabs(v98)
    v100 = v99 < v2
    v101 = ca.logic_and(v7, v100)
    v102 = i4[1]
    v103 = ca.fabs(v102)
    v104 = v103 < v2
    v105 = ca.logic_and(v101, v104)
    v106 = i4[2]
    v107 = ca.fabs(v106)
    v108 = v107 < v2
    v109 = ca.logic_and(v105, v108)
    v110 = ca.logic_not(v109)
    v111 = ca.SX(0.001)
    v112 = i6[15]
    v113 = v111 <= v112
    v114 = ca.logic_or(v110, v113)
    v115 = ca.logic_not(v114)
    v116 = ca.SX(-8.0)
    v117 = ca.if_else(v115, v116, 0)
    v118 = ca.if_else(v97, v117, 0)
    v119 = ca.logic_not(v97)
    v120 = ca.SX(-7.0)
    v121 = ca.if_else(v119, v120, 0)
    v122 = v118 + v121
    v123 = ca.if_else(v87, v122, 0)
    v124 = ca.logic_not(v87)
    v125 = ca.SX(-6.0)
    v126 = ca.if_else(v124, v125, 0)
    v127 = v123 + v126
    v128 = ca.if_else(v75, v127, 0)
    v129 = ca.logic_not(v75)
    v130 = ca.SX(-5.0)
    v131 = ca.if_else(v129, v130, 0)
    v132 = v128 + v131
    v133 = ca.if_else(v63, v132, 0)
    v134 = ca.logic_not(v63)
    v135 = ca.SX(-4.0)
    v136 = ca.if_else(v134, v135, 0)
    v137 = v133 + v136
    v138 = ca.if_else(v6, v137, 0)
    v139 = ca.logic_not(v6)
    v140 = ca.SX(-2.0)
    v141 = ca.if_else(v139, v140, 0)
    v142 = v138 + v141
    v143 = v142 != v4
    v144 = ca.if_else(v143, v142, 0)
    v145 = ca.logic_not(v143)
    v146 = i7[65]
    v147 = v4 < v146
    v148 = i7[64]
    v149 = v4 < v148
    v150 = ca.logic_and(v147, v149)
    v151 = ca.fabs(v146)
    v152 = v151 < v2
    v153 = v152 == v7
    v154 = ca.logic_and(v150, v153)
    v155 = ca.fabs(v148)
    v156 = v155 < v2
    v157 = v156 == v7
    v158 = ca.logic_and(v154, v157)
    v159 = ca.logic_not(v158)
    v160 = ca.SX(8.0)
    v161 = ca.if_else(v159, v160, 0)
    v162 = i7[59]
    v163 = ca.SX(0.0025)
    v164 = v162 <= v163
    v165 = ca.fabs(v162)
    v166 = v165 < v2
    v167 = v166 == v7
    v168 = ca.logic_and(v164, v167)
    v169 = ca.logic_not(v168)
    v170 = ca.SX(9.0)
    v171 = ca.if_else(v169, v170, 0)
    v172 = i7[62]
    v173 = ca.fabs(v172)
    v174 = v173 < v2
    v175 = v174 == v7
    v176 = i5[0]
    v177 = ca.fabs(v172)
    v178 = v176 < v177
    v179 = ca.logic_and(v175, v178)
    v180 = ca.logic_not(v179)
    v181 = ca.if_else(v180, v7, 0)
    v182 = i7[45]
    v183 = v182 < v0
    v184 = v4 < v182
    v185 = ca.logic_and(v183, v184)
    v186 = ca.fabs(v182)
    v187 = v186 < v2
    v188 = v187 == v7
    v189 = ca.logic_and(v185, v188)
    v190 = ca.logic_not(v189)
    v191 = ca.SX(2.0)
    v192 = ca.if_else(v190, v191, 0)
    v193 = i7[0]
    v194 = ca.fabs(v193)
    v195 = v194 < v2
    v196 = ca.logic_and(v7, v195)
    v197 = i7[1]
    v198 = ca.fabs(v197)
    v199 = v198 < v2
    v200 = ca.logic_and(v196, v199)
    v201 = i7[2]
    v202 = ca.fabs(v201)
    v203 = v202 < v2
    v204 = ca.logic_and(v200, v203)
    v205 = i7[3]
    v206 = ca.fabs(v205)
    v207 = v206 < v2
    v208 = ca.logic_and(v204, v207)
    v209 = i7[4]
    v210 = ca.fabs(v209)
    v211 = v210 < v2
    v212 = ca.logic_and(v208, v211)
    v213 = i7[5]
    v214 = ca.fabs(v213)
    v215 = v214 < v2
    v216 = ca.logic_and(v212, v215)
    v217 = i7[6]
    v218 = ca.fabs(v217)
    v219 = v218 < v2
    v220 = ca.logic_and(v216, v219)
    v221 = i7[7]
    v222 = ca.fabs(v221)
    v223 = v222 < v2
    v224 = ca.logic_and(v220, v223)
    v225 = i7[8]
    v226 = ca.fabs(v225)
    v227 = v226 < v2
    v228 = ca.logic_and(v224, v227)
    v229 = i7[9]
    v230 = ca.fabs(v229)
    v231 = v230 < v2
    v232 = ca.logic_and(v228, v231)
    v233 = i7[10]
    v234 = ca.fabs(v233)
    v235 = v234 < v2
    v236 = ca.logic_and(v232, v235)
    v237 = i7[11]
    v238 = ca.fabs(v237)
    v239 = v238 < v2
    v240 = ca.logic_and(v236, v239)
    v241 = i7[12]
    v242 = ca.fabs(v241)
    v243 = v242 < v2
    v244 = ca.logic_and(v240, v243)
    v245 = i7[13]
    v246 = ca.fabs(v245)
    v247 = v246 < v2
    v248 = ca.logic_and(v244, v247)
    v249 = i7[14]
    v250 = ca.fabs(v249)
    v251 = v250 < v2
    v252 = ca.logic_and(v248, v251)
    v253 = i7[15]
    v254 = ca.fabs(v253)
    v255 = v254 < v2
    v256 = ca.logic_and(v252, v255)
    v257 = i7[16]
    v258 = ca.fabs(v257)
    v259 = v258 < v2
    v260 = ca.logic_and(v256, v259)
    v261 = i7[17]
    v262 = ca.fabs(v261)
    v263 = v262 < v2
    v264 = ca.logic_and(v260, v263)
    v265 = i7[18]
    v266 = ca.fabs(v265)
    v267 = v266 < v2
    v268 = ca.logic_and(v264, v267)
    v269 = i7[19]
    v270 = ca.fabs(v269)
    v271 = v270 < v2
    v272 = ca.logic_and(v268, v271)
    v273 = i7[20]
    v274 = ca.fabs(v273)
    v275 = v274 < v2
    v276 = ca.logic_and(v272, v275)
    v277 = i7[21]
    v278 = ca.fabs(v277)
    v279 = v278 < v2
    v280 = ca.logic_and(v276, v279)
    v281 = i7[22]
    v282 = ca.fabs(v281)
    v283 = v282 < v2
    v284 = ca.logic_and(v280, v283)
    v285 = i7[23]
    v286 = ca.fabs(v285)
    v287 = v286 < v2
    v288 = ca.logic_and(v284, v287)
    v289 = i7[24]
    v290 = ca.fabs(v289)
    v291 = v290 < v2
    v292 = ca.logic_and(v288, v291)
    v293 = i7[25]
    v294 = ca.fabs(v293)
    v295 = v294 < v2
    v296 = ca.logic_and(v292, v295)
    v297 = i7[26]
    v298 = ca.fabs(v297)
    v299 = v298 < v2
    v300 = ca.logic_and(v296, v299)
    v301 = i7[27]
    v302 = ca.fabs(v301)
    v303 = v302 < v2
    v304 = ca.logic_and(v300, v303)
    v305 = i7[28]
    v306 = ca.fabs(v305)
    v307 = v306 < v2
    v308 = ca.logic_and(v304, v307)
    v309 = i7[29]
    v310 = ca.fabs(v309)
    v311 = v310 < v2
    v312 = ca.logic_and(v308, v311)
    v313 = i7[30]
    v314 = ca.fabs(v313)
    v315 = v314 < v2
    v316 = ca.logic_and(v312, v315)
    v317 = i7[31]
    v318 = ca.fabs(v317)
    v319 = v318 < v2
    v320 = ca.logic_and(v316, v319)
    v321 = i7[32]
    v322 = ca.fabs(v321)
    v323 = v322 < v2
    v324 = ca.logic_and(v320, v323)
    v325 = i7[33]
    v326 = ca.fabs(v325)
    v327 = v326 < v2
    v328 = ca.logic_and(v324, v327)
    v329 = i7[34]
    v330 = ca.fabs(v329)
    v331 = v330 < v2
    v332 = ca.logic_and(v328, v331)
    v333 = i7[35]
    v334 = ca.fabs(v333)
    v335 = v334 < v2
    v336 = ca.logic_and(v332, v335)
    v337 = i7[36]
    v338 = ca.fabs(v337)
    v339 = v338 < v2
    v340 = ca.logic_and(v336, v339)
    v341 = i7[37]
    v342 = ca.fabs(v341)
    v343 = v342 < v2
    v344 = ca.logic_and(v340, v343)
    v345 = i7[38]
    v346 = ca.fabs(v345)
    v347 = v346 < v2
    v348 = ca.logic_and(v344, v347)
    v349 = i7[39]
    v350 = ca.fabs(v349)
    v351 = v350 < v2
    v352 = ca.logic_and(v348, v351)
    v353 = i7[40]
    v354 = ca.fabs(v353)
    v355 = v354 < v2
    v356 = ca.logic_and(v352, v355)
    v357 = i7[41]
    v358 = ca.fabs(v357)
    v359 = v358 < v2
    v360 = ca.logic_and(v356, v359)
    v361 = i7[42]
    v362 = ca.fabs(v361)
    v363 = v362 < v2
    v364 = ca.logic_and(v360, v363)
    v365 = i7[43]
    v366 = ca.fabs(v365)
    v367 = v366 < v2
    v368 = ca.logic_and(v364, v367)
    v369 = i7[44]
    v370 = ca.fabs(v369)
    v371 = v370 < v2
    v372 = ca.logic_and(v368, v371)
    v373 = v372 != v7
    v374 = ca.SX(3.0)
    v375 = ca.if_else(v373, v374, 0)
    v376 = ca.if_else(v189, v375, 0)
    v377 = v192 + v376
    v378 = ca.if_else(v179, v377, 0)
    v379 = v181 + v378
    v380 = ca.if_else(v168, v379, 0)
    v381 = v171 + v380
    v382 = ca.if_else(v158, v381, 0)
    v383 = v161 + v382
    v384 = v383 == v7
    v385 = v383 == v191
    v386 = ca.logic_or(v384, v385)
    v387 = v383 == v374
    v388 = ca.logic_or(v386, v387)
    v389 = ca.logic_not(v388)
    v390 = ca.if_else(v389, v383, 0)
    v391 = i3[0]
    v392 = ca.fabs(v391)
    v393 = v392 < v2
    v394 = ca.logic_and(v7, v393)
    v395 = i3[1]
    v396 = ca.fabs(v395)
    v397 = v396 < v2
    v398 = ca.logic_and(v394, v397)
    v399 = i3[2]
    v400 = ca.fabs(v399)
    v401 = v400 < v2
    v402 = ca.logic_and(v398, v401)
    v403 = v402 == v4
    v404 = v374 + v383
    v405 = ca.if_else(v403, v404, 0)
    v406 = ca.logic_not(v403)
    v407 = v391 - v8
    v408 = v407 * v407
    v409 = v395 - v12
    v410 = v409 * v409
    v411 = v408 + v410
    v412 = v399 - v16
    v413 = v412 * v412
    v414 = v411 + v413
    v415 = ca.sqrt(v414)
    v416 = v64 * v0
    v417 = v415 <= v416
    v418 = v417 == v7
    v419 = ca.SX(7.0)
    v420 = ca.if_else(v418, v419, 0)
    v421 = ca.logic_not(v418)
    v422 = ca.logic_not(v417)
    v423 = v391 - v8
    v424 = v423 * v423
    v425 = v395 - v12
    v426 = v425 * v425
    v427 = v424 + v426
    v428 = v399 - v16
    v429 = v428 * v428
    v430 = v427 + v429
    v431 = ca.sqrt(v430)
    v432 = v0 / v431
    v433 = v424 / v430
    v434 = v7 - v433
    v435 = v432 * v434
    v436 = v7 - v435
    v437 = ca.fabs(v436)
    v438 = v437 < v2
    v439 = ca.logic_and(v7, v438)
    v440 = ca.SX(-1.5)
    v441 = ca.constpow(v430, v440)
    v442 = v0 * v441
    v443 = v442 * v423
    v444 = v443 * v425
    v445 = ca.fabs(v444)
    v446 = v445 < v2
    v447 = ca.logic_and(v439, v446)
    v448 = v0 * v441
    v449 = v448 * v423
    v450 = v449 * v428
    v451 = ca.fabs(v450)
    v452 = v451 < v2
    v453 = ca.logic_and(v447, v452)
    v454 = ca.fabs(v444)
    v455 = v454 < v2
    v456 = ca.logic_and(v453, v455)
    v457 = v0 / v431
    v458 = v426 / v430
    v459 = v7 - v458
    v460 = v457 * v459
    v461 = v7 - v460
    v462 = ca.fabs(v461)
    v463 = v462 < v2
    v464 = ca.logic_and(v456, v463)
    v465 = v0 * v441
    v466 = v465 * v425
    v467 = v466 * v428
    v468 = ca.fabs(v467)
    v469 = v468 < v2
    v470 = ca.logic_and(v464, v469)
    v471 = ca.fabs(v450)
    v472 = v471 < v2
    v473 = ca.logic_and(v470, v472)
    v474 = ca.fabs(v467)
    v475 = v474 < v2
    v476 = ca.logic_and(v473, v475)
    v477 = v0 / v431
    v478 = v429 / v430
    v479 = v7 - v478
    v480 = v477 * v479
    v481 = v7 - v480
    v482 = ca.fabs(v481)
    v483 = v482 < v2
    v484 = ca.logic_and(v476, v483)
    v485 = ca.logic_and(v484, v7)
    v486 = v428 / v430
    v487 = ca.fabs(v486)
    v488 = v487 < v2
    v489 = ca.logic_and(v485, v488)
    v490 = v425 / v430
    v491 = ca.fabs(v490)
    v492 = v491 < v2
    v493 = ca.logic_and(v489, v492)
    v494 = v428 / v430
    v495 = ca.fabs(v494)
    v496 = v495 < v2
    v497 = ca.logic_and(v493, v496)
    v498 = ca.logic_and(v497, v7)
    v499 = v423 / v430
    v500 = ca.fabs(v499)
    v501 = v500 < v2
    v502 = ca.logic_and(v498, v501)
    v503 = v425 / v430
    v504 = ca.fabs(v503)
    v505 = v504 < v2
    v506 = ca.logic_and(v502, v505)
    v507 = v423 / v430
    v508 = ca.fabs(v507)
    v509 = v508 < v2
    v510 = ca.logic_and(v506, v509)
    v511 = ca.logic_and(v510, v7)
    v512 = ca.logic_and(v422, v511)
    v513 = v512 == v4
    v514 = ca.SX(11.0)
    v515 = ca.if_else(v513, v514, 0)
    v516 = ca.logic_not(v513)
    v517 = ca.if_else(v516, v383, 0)
    v518 = v515 + v517
    v519 = ca.if_else(v421, v518, 0)
    v520 = v420 + v519
    v521 = ca.if_else(v406, v520, 0)
    v522 = v405 + v521
    v523 = ca.if_else(v388, v522, 0)
    v524 = v390 + v523
    v525 = ca.if_else(v145, v524, 0)
    v526 = v144 + v525
    v528 = v526 == v4
    v530 = v7 <= v526
    v531 = v526 <= v374
    v532 = ca.logic_and(v530, v531)
    return ca.Function('flexjac_threed_api_flexion_jacobian_3d_s2', [i0, i1, i2, i3, i4, i5, i6, i7], [ca.vertcat(v526), ca.vertcat(v528), ca.vertcat(v532)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7'], ['o0', 'o1', 'o2'])


def _build_flexjac_threed_api_flexion_jacobian_3d_s3():
    """flexjac_threed_api_flexion_jacobian_3d_s3: 93 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 3, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 16, 1)
    i7 = ca.SX.sym('i7', 67, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 1, 1)
    i10 = ca.SX.sym('i10', 1, 1)
    v0 = i9[0]
    v1 = i0[0]
    v2 = ca.if_else(v0, v1, 0)
    v3 = ca.logic_not(v0)
    v4 = ca.SX(-0.25)
    v5 = ca.if_else(v3, v4, 0)
    v6 = v2 + v5
    v8 = i0[1]
    v9 = ca.if_else(v0, v8, 0)
    v11 = i0[2]
    v12 = ca.if_else(v0, v11, 0)
    v14 = i0[3]
    v15 = ca.if_else(v0, v14, 0)
    v16 = ca.SX(0.6105945112274896)
    v17 = ca.if_else(v3, v16, 0)
    v18 = v15 + v17
    v20 = i0[4]
    v21 = ca.if_else(v0, v20, 0)
    v22 = ca.SX(0.35830497375121617)
    v23 = ca.if_else(v3, v22, 0)
    v24 = v21 + v23
    v26 = i0[5]
    v27 = ca.if_else(v0, v26, 0)
    v28 = ca.SX(0.6047582143498739)
    v29 = ca.if_else(v3, v28, 0)
    v30 = v27 + v29
    v32 = i0[6]
    v33 = ca.if_else(v0, v32, 0)
    v34 = ca.SX(0.36477306756441774)
    v35 = ca.if_else(v3, v34, 0)
    v36 = v33 + v35
    v38 = i1[0]
    v39 = ca.if_else(v0, v38, 0)
    v40 = ca.logic_not(v0)
    v41 = ca.SX(0.10498097185088706)
    v42 = ca.if_else(v40, v41, 0)
    v43 = v39 + v42
    v45 = i1[1]
    v46 = ca.if_else(v0, v45, 0)
    v47 = ca.SX(0.0036041674328945996)
    v48 = ca.if_else(v40, v47, 0)
    v49 = v46 + v48
    v51 = i1[2]
    v52 = ca.if_else(v0, v51, 0)
    v53 = ca.SX(0.0007208334865789202)
    v54 = ca.if_else(v40, v53, 0)
    v55 = v52 + v54
    v57 = i1[3]
    v58 = ca.if_else(v0, v57, 0)
    v59 = ca.SX(0.598051536790403)
    v60 = ca.if_else(v40, v59, 0)
    v61 = v58 + v60
    v63 = i1[4]
    v64 = ca.if_else(v0, v63, 0)
    v65 = ca.SX(0.3720166378871972)
    v66 = ca.if_else(v40, v65, 0)
    v67 = v64 + v66
    v69 = i1[5]
    v70 = ca.if_else(v0, v69, 0)
    v71 = ca.SX(0.6170791070149171)
    v72 = ca.if_else(v40, v71, 0)
    v73 = v70 + v72
    v75 = i1[6]
    v76 = ca.if_else(v0, v75, 0)
    v77 = ca.SX(0.3509292751587074)
    v78 = ca.if_else(v40, v77, 0)
    v79 = v76 + v78
    v81 = i2[0]
    v82 = ca.if_else(v0, v81, 0)
    v83 = ca.logic_not(v0)
    v84 = ca.SX(0.355)
    v85 = ca.if_else(v83, v84, 0)
    v86 = v82 + v85
    v88 = ca.SX(0.0)
    v91 = ca.SX(1.0)
    return ca.Function('flexjac_threed_api_flexion_jacobian_3d_s3', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10], [ca.vertcat(v6, v9, v12, v18, v24, v30, v36), ca.vertcat(v43, v49, v55, v61, v67, v73, v79), ca.vertcat(v86), ca.vertcat(v88, v88, v91)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10'], ['o0', 'o1', 'o2', 'o3'])


def _build_flexjac_threed_api_flexion_jacobian_3d_s4():
    """flexjac_threed_api_flexion_jacobian_3d_s4: 30 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 3, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 16, 1)
    i7 = ca.SX.sym('i7', 67, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 1, 1)
    i10 = ca.SX.sym('i10', 1, 1)
    i11 = ca.SX.sym('i11', 67, 1)
    v0 = i10[0]
    v1 = i0[0]
    v2 = ca.if_else(v0, v1, 0)
    v3 = ca.logic_not(v0)
    v4 = ca.SX(-0.25)
    v5 = ca.if_else(v3, v4, 0)
    v6 = v2 + v5
    v8 = i0[1]
    v9 = ca.if_else(v0, v8, 0)
    v11 = i0[2]
    v12 = ca.if_else(v0, v11, 0)
    v14 = i3[0]
    v15 = ca.if_else(v0, v14, 0)
    v17 = i3[1]
    v18 = ca.if_else(v0, v17, 0)
    v20 = i3[2]
    v21 = ca.if_else(v0, v20, 0)
    v23 = i2[0]
    v24 = ca.if_else(v0, v23, 0)
    v25 = ca.logic_not(v0)
    v26 = ca.SX(0.355)
    v27 = ca.if_else(v25, v26, 0)
    v28 = v24 + v27
    return ca.Function('flexjac_threed_api_flexion_jacobian_3d_s4', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11], [ca.vertcat(v6, v9, v12), ca.vertcat(v15, v18, v21), ca.vertcat(v28)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10', 'i11'], ['o0', 'o1', 'o2'])


def _build_flexjac_threed_api_flexion_jacobian_3d_s5():
    """flexjac_threed_api_flexion_jacobian_3d_s5: 589 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 3, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 16, 1)
    i7 = ca.SX.sym('i7', 67, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 1, 1)
    i10 = ca.SX.sym('i10', 1, 1)
    i11 = ca.SX.sym('i11', 67, 1)
    i12 = ca.SX.sym('i12', 18, 1)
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
    v14 = i11[3]
    v15 = ca.if_else(v0, v14, 0)
    v16 = ca.logic_not(v0)
    v17 = i12[3]
    v18 = ca.if_else(v4, v17, 0)
    v19 = ca.logic_not(v4)
    v20 = ca.if_else(v19, v8, 0)
    v21 = v18 + v20
    v22 = ca.if_else(v16, v21, 0)
    v23 = v15 + v22
    v25 = i11[6]
    v26 = ca.if_else(v0, v25, 0)
    v27 = ca.logic_not(v0)
    v28 = i12[6]
    v29 = ca.if_else(v4, v28, 0)
    v30 = ca.logic_not(v4)
    v31 = ca.if_else(v30, v8, 0)
    v32 = v29 + v31
    v33 = ca.if_else(v27, v32, 0)
    v34 = v26 + v33
    v36 = i11[1]
    v37 = ca.if_else(v0, v36, 0)
    v38 = ca.logic_not(v0)
    v39 = i12[1]
    v40 = ca.if_else(v4, v39, 0)
    v41 = ca.logic_not(v4)
    v42 = ca.if_else(v41, v8, 0)
    v43 = v40 + v42
    v44 = ca.if_else(v38, v43, 0)
    v45 = v37 + v44
    v47 = i11[4]
    v48 = ca.if_else(v0, v47, 0)
    v49 = ca.logic_not(v0)
    v50 = i12[4]
    v51 = ca.if_else(v4, v50, 0)
    v52 = ca.logic_not(v4)
    v53 = ca.if_else(v52, v8, 0)
    v54 = v51 + v53
    v55 = ca.if_else(v49, v54, 0)
    v56 = v48 + v55
    v58 = i11[7]
    v59 = ca.if_else(v0, v58, 0)
    v60 = ca.logic_not(v0)
    v61 = i12[7]
    v62 = ca.if_else(v4, v61, 0)
    v63 = ca.logic_not(v4)
    v64 = ca.if_else(v63, v8, 0)
    v65 = v62 + v64
    v66 = ca.if_else(v60, v65, 0)
    v67 = v59 + v66
    v69 = i11[2]
    v70 = ca.if_else(v0, v69, 0)
    v71 = ca.logic_not(v0)
    v72 = i12[2]
    v73 = ca.if_else(v4, v72, 0)
    v74 = ca.logic_not(v4)
    v75 = ca.if_else(v74, v8, 0)
    v76 = v73 + v75
    v77 = ca.if_else(v71, v76, 0)
    v78 = v70 + v77
    v80 = i11[5]
    v81 = ca.if_else(v0, v80, 0)
    v82 = ca.logic_not(v0)
    v83 = i12[5]
    v84 = ca.if_else(v4, v83, 0)
    v85 = ca.logic_not(v4)
    v86 = ca.if_else(v85, v8, 0)
    v87 = v84 + v86
    v88 = ca.if_else(v82, v87, 0)
    v89 = v81 + v88
    v91 = i11[8]
    v92 = ca.if_else(v0, v91, 0)
    v93 = ca.logic_not(v0)
    v94 = i12[8]
    v95 = ca.if_else(v4, v94, 0)
    v96 = ca.logic_not(v4)
    v97 = ca.if_else(v96, v8, 0)
    v98 = v95 + v97
    v99 = ca.if_else(v93, v98, 0)
    v100 = v92 + v99
    v102 = i11[9]
    v103 = ca.if_else(v0, v102, 0)
    v104 = ca.logic_not(v0)
    v105 = i12[9]
    v106 = ca.if_else(v4, v105, 0)
    v107 = ca.logic_not(v4)
    v108 = ca.if_else(v107, v8, 0)
    v109 = v106 + v108
    v110 = ca.if_else(v104, v109, 0)
    v111 = v103 + v110
    v113 = i11[12]
    v114 = ca.if_else(v0, v113, 0)
    v115 = ca.logic_not(v0)
    v116 = i12[12]
    v117 = ca.if_else(v4, v116, 0)
    v118 = ca.logic_not(v4)
    v119 = ca.if_else(v118, v8, 0)
    v120 = v117 + v119
    v121 = ca.if_else(v115, v120, 0)
    v122 = v114 + v121
    v124 = i11[15]
    v125 = ca.if_else(v0, v124, 0)
    v126 = ca.logic_not(v0)
    v127 = i12[15]
    v128 = ca.if_else(v4, v127, 0)
    v129 = ca.logic_not(v4)
    v130 = ca.if_else(v129, v8, 0)
    v131 = v128 + v130
    v132 = ca.if_else(v126, v131, 0)
    v133 = v125 + v132
    v135 = i11[10]
    v136 = ca.if_else(v0, v135, 0)
    v137 = ca.logic_not(v0)
    v138 = i12[10]
    v139 = ca.if_else(v4, v138, 0)
    v140 = ca.logic_not(v4)
    v141 = ca.if_else(v140, v8, 0)
    v142 = v139 + v141
    v143 = ca.if_else(v137, v142, 0)
    v144 = v136 + v143
    v146 = i11[13]
    v147 = ca.if_else(v0, v146, 0)
    v148 = ca.logic_not(v0)
    v149 = i12[13]
    v150 = ca.if_else(v4, v149, 0)
    v151 = ca.logic_not(v4)
    v152 = ca.if_else(v151, v8, 0)
    v153 = v150 + v152
    v154 = ca.if_else(v148, v153, 0)
    v155 = v147 + v154
    v157 = i11[16]
    v158 = ca.if_else(v0, v157, 0)
    v159 = ca.logic_not(v0)
    v160 = i12[16]
    v161 = ca.if_else(v4, v160, 0)
    v162 = ca.logic_not(v4)
    v163 = ca.if_else(v162, v8, 0)
    v164 = v161 + v163
    v165 = ca.if_else(v159, v164, 0)
    v166 = v158 + v165
    v168 = i11[11]
    v169 = ca.if_else(v0, v168, 0)
    v170 = ca.logic_not(v0)
    v171 = i12[11]
    v172 = ca.if_else(v4, v171, 0)
    v173 = ca.logic_not(v4)
    v174 = ca.if_else(v173, v8, 0)
    v175 = v172 + v174
    v176 = ca.if_else(v170, v175, 0)
    v177 = v169 + v176
    v179 = i11[14]
    v180 = ca.if_else(v0, v179, 0)
    v181 = ca.logic_not(v0)
    v182 = i12[14]
    v183 = ca.if_else(v4, v182, 0)
    v184 = ca.logic_not(v4)
    v185 = ca.if_else(v184, v8, 0)
    v186 = v183 + v185
    v187 = ca.if_else(v181, v186, 0)
    v188 = v180 + v187
    v190 = i11[17]
    v191 = ca.if_else(v0, v190, 0)
    v192 = ca.logic_not(v0)
    v193 = i12[17]
    v194 = ca.if_else(v4, v193, 0)
    v195 = ca.logic_not(v4)
    v196 = ca.if_else(v195, v8, 0)
    v197 = v194 + v196
    v198 = ca.if_else(v192, v197, 0)
    v199 = v191 + v198
    v201 = i11[18]
    v202 = ca.if_else(v0, v201, 0)
    v203 = ca.logic_not(v0)
    v204 = ca.if_else(v4, v105, 0)
    v205 = ca.logic_not(v4)
    v206 = ca.if_else(v205, v8, 0)
    v207 = v204 + v206
    v208 = ca.if_else(v203, v207, 0)
    v209 = v202 + v208
    v211 = i11[21]
    v212 = ca.if_else(v0, v211, 0)
    v213 = ca.logic_not(v0)
    v214 = ca.if_else(v4, v116, 0)
    v215 = ca.logic_not(v4)
    v216 = ca.if_else(v215, v8, 0)
    v217 = v214 + v216
    v218 = ca.if_else(v213, v217, 0)
    v219 = v212 + v218
    v221 = i11[24]
    v222 = ca.if_else(v0, v221, 0)
    v223 = ca.logic_not(v0)
    v224 = ca.if_else(v4, v127, 0)
    v225 = ca.logic_not(v4)
    v226 = ca.if_else(v225, v8, 0)
    v227 = v224 + v226
    v228 = ca.if_else(v223, v227, 0)
    v229 = v222 + v228
    v231 = i11[19]
    v232 = ca.if_else(v0, v231, 0)
    v233 = ca.logic_not(v0)
    v234 = ca.if_else(v4, v138, 0)
    v235 = ca.logic_not(v4)
    v236 = ca.if_else(v235, v8, 0)
    v237 = v234 + v236
    v238 = ca.if_else(v233, v237, 0)
    v239 = v232 + v238
    v241 = i11[22]
    v242 = ca.if_else(v0, v241, 0)
    v243 = ca.logic_not(v0)
    v244 = ca.if_else(v4, v149, 0)
    v245 = ca.logic_not(v4)
    v246 = ca.if_else(v245, v8, 0)
    v247 = v244 + v246
    v248 = ca.if_else(v243, v247, 0)
    v249 = v242 + v248
    v251 = i11[25]
    v252 = ca.if_else(v0, v251, 0)
    v253 = ca.logic_not(v0)
    v254 = ca.if_else(v4, v160, 0)
    v255 = ca.logic_not(v4)
    v256 = ca.if_else(v255, v8, 0)
    v257 = v254 + v256
    v258 = ca.if_else(v253, v257, 0)
    v259 = v252 + v258
    v261 = i11[20]
    v262 = ca.if_else(v0, v261, 0)
    v263 = ca.logic_not(v0)
    v264 = ca.if_else(v4, v171, 0)
    v265 = ca.logic_not(v4)
    v266 = ca.if_else(v265, v8, 0)
    v267 = v264 + v266
    v268 = ca.if_else(v263, v267, 0)
    v269 = v262 + v268
    v271 = i11[23]
    v272 = ca.if_else(v0, v271, 0)
    v273 = ca.logic_not(v0)
    v274 = ca.if_else(v4, v182, 0)
    v275 = ca.logic_not(v4)
    v276 = ca.if_else(v275, v8, 0)
    v277 = v274 + v276
    v278 = ca.if_else(v273, v277, 0)
    v279 = v272 + v278
    v281 = i11[26]
    v282 = ca.if_else(v0, v281, 0)
    v283 = ca.logic_not(v0)
    v284 = ca.if_else(v4, v193, 0)
    v285 = ca.logic_not(v4)
    v286 = ca.if_else(v285, v8, 0)
    v287 = v284 + v286
    v288 = ca.if_else(v283, v287, 0)
    v289 = v282 + v288
    v291 = i11[27]
    v292 = ca.if_else(v0, v291, 0)
    v293 = ca.logic_not(v0)
    v294 = ca.if_else(v4, v5, 0)
    v295 = ca.logic_not(v4)
    v296 = ca.if_else(v295, v8, 0)
    v297 = v294 + v296
    v298 = ca.if_else(v293, v297, 0)
    v299 = v292 + v298
    v301 = i11[30]
    v302 = ca.if_else(v0, v301, 0)
    v303 = ca.logic_not(v0)
    v304 = ca.if_else(v4, v17, 0)
    v305 = ca.logic_not(v4)
    v306 = ca.if_else(v305, v8, 0)
    v307 = v304 + v306
    v308 = ca.if_else(v303, v307, 0)
    v309 = v302 + v308
    v311 = i11[33]
    v312 = ca.if_else(v0, v311, 0)
    v313 = ca.logic_not(v0)
    v314 = ca.if_else(v4, v28, 0)
    v315 = ca.logic_not(v4)
    v316 = ca.if_else(v315, v8, 0)
    v317 = v314 + v316
    v318 = ca.if_else(v313, v317, 0)
    v319 = v312 + v318
    v321 = i11[28]
    v322 = ca.if_else(v0, v321, 0)
    v323 = ca.logic_not(v0)
    v324 = ca.if_else(v4, v39, 0)
    v325 = ca.logic_not(v4)
    v326 = ca.if_else(v325, v8, 0)
    v327 = v324 + v326
    v328 = ca.if_else(v323, v327, 0)
    v329 = v322 + v328
    v331 = i11[31]
    v332 = ca.if_else(v0, v331, 0)
    v333 = ca.logic_not(v0)
    v334 = ca.if_else(v4, v50, 0)
    v335 = ca.logic_not(v4)
    v336 = ca.if_else(v335, v8, 0)
    v337 = v334 + v336
    v338 = ca.if_else(v333, v337, 0)
    v339 = v332 + v338
    v341 = i11[34]
    v342 = ca.if_else(v0, v341, 0)
    v343 = ca.logic_not(v0)
    v344 = ca.if_else(v4, v61, 0)
    v345 = ca.logic_not(v4)
    v346 = ca.if_else(v345, v8, 0)
    v347 = v344 + v346
    v348 = ca.if_else(v343, v347, 0)
    v349 = v342 + v348
    v351 = i11[29]
    v352 = ca.if_else(v0, v351, 0)
    v353 = ca.logic_not(v0)
    v354 = ca.if_else(v4, v72, 0)
    v355 = ca.logic_not(v4)
    v356 = ca.if_else(v355, v8, 0)
    v357 = v354 + v356
    v358 = ca.if_else(v353, v357, 0)
    v359 = v352 + v358
    v361 = i11[32]
    v362 = ca.if_else(v0, v361, 0)
    v363 = ca.logic_not(v0)
    v364 = ca.if_else(v4, v83, 0)
    v365 = ca.logic_not(v4)
    v366 = ca.if_else(v365, v8, 0)
    v367 = v364 + v366
    v368 = ca.if_else(v363, v367, 0)
    v369 = v362 + v368
    v371 = i11[35]
    v372 = ca.if_else(v0, v371, 0)
    v373 = ca.logic_not(v0)
    v374 = ca.if_else(v4, v94, 0)
    v375 = ca.logic_not(v4)
    v376 = ca.if_else(v375, v8, 0)
    v377 = v374 + v376
    v378 = ca.if_else(v373, v377, 0)
    v379 = v372 + v378
    v381 = i11[36]
    v382 = ca.if_else(v0, v381, 0)
    v383 = ca.logic_not(v0)
    v384 = ca.if_else(v4, v105, 0)
    v385 = ca.logic_not(v4)
    v386 = ca.if_else(v385, v8, 0)
    v387 = v384 + v386
    v388 = ca.if_else(v383, v387, 0)
    v389 = v382 + v388
    v391 = i11[39]
    v392 = ca.if_else(v0, v391, 0)
    v393 = ca.logic_not(v0)
    v394 = ca.if_else(v4, v116, 0)
    v395 = ca.logic_not(v4)
    v396 = ca.if_else(v395, v8, 0)
    v397 = v394 + v396
    v398 = ca.if_else(v393, v397, 0)
    v399 = v392 + v398
    v401 = i11[42]
    v402 = ca.if_else(v0, v401, 0)
    v403 = ca.logic_not(v0)
    v404 = ca.if_else(v4, v127, 0)
    v405 = ca.logic_not(v4)
    v406 = ca.if_else(v405, v8, 0)
    v407 = v404 + v406
    v408 = ca.if_else(v403, v407, 0)
    v409 = v402 + v408
    v411 = i11[37]
    v412 = ca.if_else(v0, v411, 0)
    v413 = ca.logic_not(v0)
    v414 = ca.if_else(v4, v138, 0)
    v415 = ca.logic_not(v4)
    v416 = ca.if_else(v415, v8, 0)
    v417 = v414 + v416
    v418 = ca.if_else(v413, v417, 0)
    v419 = v412 + v418
    v421 = i11[40]
    v422 = ca.if_else(v0, v421, 0)
    v423 = ca.logic_not(v0)
    v424 = ca.if_else(v4, v149, 0)
    v425 = ca.logic_not(v4)
    v426 = ca.if_else(v425, v8, 0)
    v427 = v424 + v426
    v428 = ca.if_else(v423, v427, 0)
    v429 = v422 + v428
    v431 = i11[43]
    v432 = ca.if_else(v0, v431, 0)
    v433 = ca.logic_not(v0)
    v434 = ca.if_else(v4, v160, 0)
    v435 = ca.logic_not(v4)
    v436 = ca.if_else(v435, v8, 0)
    v437 = v434 + v436
    v438 = ca.if_else(v433, v437, 0)
    v439 = v432 + v438
    v441 = i11[38]
    v442 = ca.if_else(v0, v441, 0)
    v443 = ca.logic_not(v0)
    v444 = ca.if_else(v4, v171, 0)
    v445 = ca.logic_not(v4)
    v446 = ca.if_else(v445, v8, 0)
    v447 = v444 + v446
    v448 = ca.if_else(v443, v447, 0)
    v449 = v442 + v448
    v451 = i11[41]
    v452 = ca.if_else(v0, v451, 0)
    v453 = ca.logic_not(v0)
    v454 = ca.if_else(v4, v182, 0)
    v455 = ca.logic_not(v4)
    v456 = ca.if_else(v455, v8, 0)
    v457 = v454 + v456
    v458 = ca.if_else(v453, v457, 0)
    v459 = v452 + v458
    v461 = i11[44]
    v462 = ca.if_else(v0, v461, 0)
    v463 = ca.logic_not(v0)
    v464 = ca.if_else(v4, v193, 0)
    v465 = ca.logic_not(v4)
    v466 = ca.if_else(v465, v8, 0)
    v467 = v464 + v466
    v468 = ca.if_else(v463, v467, 0)
    v469 = v462 + v468
    v471 = i8[0]
    v472 = ca.SX(0.0)
    v473 = v471 < v472
    v474 = ca.if_else(v473, v8, 0)
    v475 = ca.logic_not(v473)
    v476 = i7[45]
    v477 = ca.if_else(v475, v476, 0)
    v478 = v474 + v477
    v480 = ca.if_else(v473, v8, 0)
    v481 = ca.logic_not(v473)
    v482 = i7[46]
    v483 = ca.if_else(v481, v482, 0)
    v484 = v480 + v483
    v486 = ca.if_else(v473, v8, 0)
    v487 = ca.logic_not(v473)
    v488 = i7[47]
    v489 = ca.if_else(v487, v488, 0)
    v490 = v486 + v489
    v492 = ca.if_else(v473, v8, 0)
    v493 = ca.logic_not(v473)
    v494 = i7[48]
    v495 = ca.if_else(v493, v494, 0)
    v496 = v492 + v495
    v498 = ca.if_else(v473, v8, 0)
    v499 = ca.logic_not(v473)
    v500 = i7[49]
    v501 = ca.if_else(v499, v500, 0)
    v502 = v498 + v501
    v504 = ca.if_else(v473, v8, 0)
    v505 = ca.logic_not(v473)
    v506 = i7[50]
    v507 = ca.if_else(v505, v506, 0)
    v508 = v504 + v507
    v510 = ca.if_else(v473, v8, 0)
    v511 = ca.logic_not(v473)
    v512 = i7[51]
    v513 = ca.if_else(v511, v512, 0)
    v514 = v510 + v513
    v516 = ca.if_else(v473, v8, 0)
    v517 = ca.logic_not(v473)
    v518 = i7[52]
    v519 = ca.if_else(v517, v518, 0)
    v520 = v516 + v519
    v522 = ca.if_else(v473, v8, 0)
    v523 = ca.logic_not(v473)
    v524 = i7[53]
    v525 = ca.if_else(v523, v524, 0)
    v526 = v522 + v525
    v528 = ca.if_else(v473, v8, 0)
    v529 = ca.logic_not(v473)
    v530 = i7[54]
    v531 = ca.if_else(v529, v530, 0)
    v532 = v528 + v531
    v534 = ca.if_else(v473, v8, 0)
    v535 = ca.logic_not(v473)
    v536 = i7[55]
    v537 = ca.if_else(v535, v536, 0)
    v538 = v534 + v537
    v540 = ca.if_else(v473, v8, 0)
    v541 = ca.logic_not(v473)
    v542 = i7[56]
    v543 = ca.if_else(v541, v542, 0)
    v544 = v540 + v543
    v546 = ca.if_else(v473, v8, 0)
    v547 = ca.logic_not(v473)
    v548 = i7[57]
    v549 = ca.if_else(v547, v548, 0)
    v550 = v546 + v549
    v552 = ca.if_else(v473, v8, 0)
    v553 = ca.logic_not(v473)
    v554 = i7[58]
    v555 = ca.if_else(v553, v554, 0)
    v556 = v552 + v555
    v558 = ca.if_else(v473, v8, 0)
    v559 = ca.logic_not(v473)
    v560 = i7[59]
    v561 = ca.if_else(v559, v560, 0)
    v562 = v558 + v561
    v564 = ca.if_else(v473, v8, 0)
    v565 = ca.logic_not(v473)
    v566 = i7[60]
    v567 = ca.if_else(v565, v566, 0)
    v568 = v564 + v567
    v570 = ca.if_else(v473, v8, 0)
    v571 = ca.logic_not(v473)
    v572 = i7[61]
    v573 = ca.if_else(v571, v572, 0)
    v574 = v570 + v573
    v576 = ca.if_else(v473, v8, 0)
    v577 = ca.logic_not(v473)
    v578 = i7[62]
    v579 = ca.if_else(v577, v578, 0)
    v580 = v576 + v579
    v582 = ca.if_else(v473, v8, 0)
    v583 = ca.logic_not(v473)
    v584 = i7[63]
    v585 = ca.if_else(v583, v584, 0)
    v586 = v582 + v585
    return ca.Function('flexjac_threed_api_flexion_jacobian_3d_s5', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11, i12], [ca.reshape(ca.vertcat(v12, v23, v34, v45, v56, v67, v78, v89, v100), 3, 3), ca.reshape(ca.vertcat(v111, v122, v133, v144, v155, v166, v177, v188, v199), 3, 3), ca.reshape(ca.vertcat(v209, v219, v229, v239, v249, v259, v269, v279, v289), 3, 3), ca.reshape(ca.vertcat(v299, v309, v319, v329, v339, v349, v359, v369, v379), 3, 3), ca.reshape(ca.vertcat(v389, v399, v409, v419, v429, v439, v449, v459, v469), 3, 3), ca.vertcat(v478), ca.vertcat(v484), ca.vertcat(v490, v496, v502), ca.vertcat(v508, v514, v520), ca.vertcat(v526, v532, v538), ca.vertcat(v544, v550, v556), ca.vertcat(v562), ca.vertcat(v568), ca.vertcat(v574), ca.vertcat(v580), ca.vertcat(v586), ca.vertcat(v471)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10', 'i11', 'i12'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11', 'o12', 'o13', 'o14', 'o15', 'o16'])


def _build_flexjac_threed_api_estimate_3d_s0():
    """flexjac_threed_api_estimate_3d_s0: 53 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    v0 = i0[0]
    v2 = i0[1]
    v4 = i0[2]
    v6 = i0[3]
    v8 = i0[4]
    v10 = i0[5]
    v12 = i0[6]
    v14 = i1[0]
    v16 = i1[1]
    v18 = i1[2]
    v20 = i1[3]
    v22 = i1[4]
    v24 = i1[5]
    v26 = i1[6]
    v28 = i2[0]
    v30 = ca.SX(1.0)
    v31 = i3[0]
    v32 = ca.fabs(v31)
    v33 = ca.SX(float("inf"))
    v34 = v32 < v33
    v35 = ca.logic_and(v30, v34)
    v36 = i3[1]
    v37 = ca.fabs(v36)
    v38 = v37 < v33
    v39 = ca.logic_and(v35, v38)
    v40 = i3[2]
    v41 = ca.fabs(v40)
    v42 = v41 < v33
    v43 = ca.logic_and(v39, v42)
    v44 = ca.if_else(v43, v31, 0)
    v46 = ca.if_else(v43, v36, 0)
    v48 = ca.if_else(v43, v40, 0)
    v49 = ca.logic_not(v43)
    v50 = ca.if_else(v49, v30, 0)
    v51 = v48 + v50
    return ca.Function('flexjac_threed_api_estimate_3d_s0', [i0, i1, i2, i3, i4], [ca.vertcat(v0, v2, v4, v6, v8, v10, v12), ca.vertcat(v14, v16, v18, v20, v22, v24, v26), ca.vertcat(v28), ca.vertcat(v44, v46, v51)], ['i0', 'i1', 'i2', 'i3', 'i4'], ['o0', 'o1', 'o2', 'o3'])


def _build_flexjac_threed_api_estimate_3d_s1():
    """flexjac_threed_api_estimate_3d_s1: 74 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 16, 1)
    v0 = i0[0]
    v2 = i0[1]
    v4 = i0[2]
    v6 = i0[3]
    v8 = i0[4]
    v10 = i0[5]
    v12 = i0[6]
    v14 = i1[0]
    v16 = i1[1]
    v18 = i1[2]
    v20 = i1[3]
    v22 = i1[4]
    v24 = i1[5]
    v26 = i1[6]
    v28 = i2[0]
    v30 = ca.SX(1.0)
    v31 = i3[0]
    v32 = ca.fabs(v31)
    v33 = ca.SX(float("inf"))
    v34 = v32 < v33
    v35 = ca.logic_and(v30, v34)
    v36 = i3[1]
    v37 = ca.fabs(v36)
    v38 = v37 < v33
    v39 = ca.logic_and(v35, v38)
    v40 = i3[2]
    v41 = ca.fabs(v40)
    v42 = v41 < v33
    v43 = ca.logic_and(v39, v42)
    v44 = ca.logic_not(v43)
    v45 = ca.SX(0.001)
    v46 = i5[15]
    v47 = v45 <= v46
    v48 = ca.logic_not(v47)
    v49 = ca.logic_and(v44, v48)
    v50 = ca.if_else(v49, v30, 0)
    v51 = ca.logic_not(v49)
    v52 = ca.fabs(v31)
    v53 = v52 < v33
    v54 = ca.logic_and(v30, v53)
    v55 = ca.fabs(v36)
    v56 = v55 < v33
    v57 = ca.logic_and(v54, v56)
    v58 = ca.fabs(v40)
    v59 = v58 < v33
    v60 = ca.logic_and(v57, v59)
    v61 = ca.if_else(v60, v31, 0)
    v62 = ca.if_else(v51, v61, 0)
    v63 = v50 + v62
    v65 = ca.if_else(v60, v36, 0)
    v66 = ca.if_else(v51, v65, 0)
    v68 = ca.if_else(v60, v40, 0)
    v69 = ca.logic_not(v60)
    v70 = ca.if_else(v69, v30, 0)
    v71 = v68 + v70
    v72 = ca.if_else(v51, v71, 0)
    return ca.Function('flexjac_threed_api_estimate_3d_s1', [i0, i1, i2, i3, i4, i5], [ca.vertcat(v0, v2, v4, v6, v8, v10, v12), ca.vertcat(v14, v16, v18, v20, v22, v24, v26), ca.vertcat(v28), ca.vertcat(v63, v66, v72)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0', 'o1', 'o2', 'o3'])


def _build_flexjac_threed_api_estimate_3d_s2():
    """flexjac_threed_api_estimate_3d_s2: 510 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 7, 1)
    i1 = ca.SX.sym('i1', 7, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 3, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 16, 1)
    i6 = ca.SX.sym('i6', 67, 1)
    v0 = i2[0]
    v1 = ca.fabs(v0)
    v2 = ca.SX(float("inf"))
    v3 = v1 < v2
    v4 = ca.SX(0.0)
    v5 = v4 < v0
    v6 = ca.logic_and(v3, v5)
    v7 = ca.SX(1.0)
    v8 = i0[0]
    v9 = ca.fabs(v8)
    v10 = v9 < v2
    v11 = ca.logic_and(v7, v10)
    v12 = i0[1]
    v13 = ca.fabs(v12)
    v14 = v13 < v2
    v15 = ca.logic_and(v11, v14)
    v16 = i0[2]
    v17 = ca.fabs(v16)
    v18 = v17 < v2
    v19 = ca.logic_and(v15, v18)
    v20 = i0[3]
    v21 = ca.fabs(v20)
    v22 = v21 < v2
    v23 = ca.logic_and(v19, v22)
    v24 = i0[4]
    v25 = ca.fabs(v24)
    v26 = v25 < v2
    v27 = ca.logic_and(v23, v26)
    v28 = i0[5]
    v29 = ca.fabs(v28)
    v30 = v29 < v2
    v31 = ca.logic_and(v27, v30)
    v32 = i0[6]
    v33 = ca.fabs(v32)
    v34 = v33 < v2
    v35 = ca.logic_and(v31, v34)
    v36 = i1[0]
    v37 = ca.fabs(v36)
    v38 = v37 < v2
    v39 = ca.logic_and(v35, v38)
    v40 = i1[1]
    v41 = ca.fabs(v40)
    v42 = v41 < v2
    v43 = ca.logic_and(v39, v42)
    v44 = i1[2]
    v45 = ca.fabs(v44)
    v46 = v45 < v2
    v47 = ca.logic_and(v43, v46)
    v48 = i1[3]
    v49 = ca.fabs(v48)
    v50 = v49 < v2
    v51 = ca.logic_and(v47, v50)
    v52 = i1[4]
    v53 = ca.fabs(v52)
    v54 = v53 < v2
    v55 = ca.logic_and(v51, v54)
    v56 = i1[5]
    v57 = ca.fabs(v56)
    v58 = v57 < v2
    v59 = ca.logic_and(v55, v58)
    v60 = i1[6]
    v61 = ca.fabs(v60)
    v62 = v61 < v2
    v63 = ca.logic_and(v59, v62)
    v64 = ca.SX(1e-12)
    v65 = v64 * v0
    v66 = v65 * v65
    v67 = v36 - v8
    v68 = v67 * v67
    v69 = v40 - v12
    v70 = v69 * v69
    v71 = v68 + v70
    v72 = v44 - v16
    v73 = v72 * v72
    v74 = v71 + v73
    v75 = v66 < v74
    v76 = ca.SX(0.998001)
    v77 = v20 * v20
    v78 = v24 * v24
    v79 = v77 + v78
    v80 = v28 * v28
    v81 = v79 + v80
    v82 = v32 * v32
    v83 = v81 + v82
    v84 = v76 <= v83
    v85 = ca.SX(1.0020009999999997)
    v86 = v83 <= v85
    v87 = ca.logic_and(v84, v86)
    v88 = v48 * v48
    v89 = v52 * v52
    v90 = v88 + v89
    v91 = v56 * v56
    v92 = v90 + v91
    v93 = v60 * v60
    v94 = v92 + v93
    v95 = v76 <= v94
    v96 = v94 <= v85
    v97 = ca.logic_and(v95, v96)
    v98 = i3[0]
    v99 = ca.fabs(v98)
    v100 = v99 < v2
    v101 = ca.logic_and(v7, v100)
    v102 = i3[1]
    v103 = ca.fabs(v102)
    v104 = v103 < v2
    v105 = ca.logic_and(v101, v104)
    v106 = i3[2]
    v107 = ca.fabs(v106)
    v108 = v107 < v2
    v109 = ca.logic_and(v105, v108)
    v110 = ca.logic_not(v109)
    v111 = ca.SX(0.001)
    v112 = i5[15]
    v113 = v111 <= v112
    v114 = ca.logic_or(v110, v113)
    v115 = ca.logic_not(v114)
    v116 = ca.SX(-8.0)
    v117 = ca.if_else(v115, v116, 0)
    v118 = ca.if_else(v97, v117, 0)
    v119 = ca.logic_not(v97)
    v120 = ca.SX(-7.0)
    v121 = ca.if_else(v119, v120, 0)
    v122 = v118 + v121
    v123 = ca.if_else(v87, v122, 0)
    v124 = ca.logic_not(v87)
    v125 = ca.SX(-6.0)
    v126 = ca.if_else(v124, v125, 0)
    v127 = v123 + v126
    v128 = ca.if_else(v75, v127, 0)
    v129 = ca.logic_not(v75)
    v130 = ca.SX(-5.0)
    v131 = ca.if_else(v129, v130, 0)
    v132 = v128 + v131
    v133 = ca.if_else(v63, v132, 0)
    v134 = ca.logic_not(v63)
    v135 = ca.SX(-4.0)
    v136 = ca.if_else(v134, v135, 0)
    v137 = v133 + v136
    v138 = ca.if_else(v6, v137, 0)
    v139 = ca.logic_not(v6)
    v140 = ca.SX(-2.0)
    v141 = ca.if_else(v139, v140, 0)
    v142 = v138 + v141
    v143 = v142 != v4
    v144 = ca.if_else(v143, v142, 0)
    v145 = ca.logic_not(v143)
    v146 = i6[65]
    v147 = v4 < v146
    v148 = i6[64]
    v149 = v4 < v148
    v150 = ca.logic_and(v147, v149)
    v151 = ca.fabs(v146)
    v152 = v151 < v2
    v153 = v152 == v7
    v154 = ca.logic_and(v150, v153)
    v155 = ca.fabs(v148)
    v156 = v155 < v2
    v157 = v156 == v7
    v158 = ca.logic_and(v154, v157)
    v159 = ca.logic_not(v158)
    v160 = ca.SX(8.0)
    v161 = ca.if_else(v159, v160, 0)
    v162 = i6[59]
    v163 = ca.SX(0.0025)
    v164 = v162 <= v163
    v165 = ca.fabs(v162)
    v166 = v165 < v2
    v167 = v166 == v7
    v168 = ca.logic_and(v164, v167)
    v169 = ca.logic_not(v168)
    v170 = ca.SX(9.0)
    v171 = ca.if_else(v169, v170, 0)
    v172 = i6[62]
    v173 = ca.fabs(v172)
    v174 = v173 < v2
    v175 = v174 == v7
    v176 = i4[0]
    v177 = ca.fabs(v172)
    v178 = v176 < v177
    v179 = ca.logic_and(v175, v178)
    v180 = ca.logic_not(v179)
    v181 = ca.if_else(v180, v7, 0)
    v182 = i6[45]
    v183 = v182 < v0
    v184 = v4 < v182
    v185 = ca.logic_and(v183, v184)
    v186 = ca.fabs(v182)
    v187 = v186 < v2
    v188 = v187 == v7
    v189 = ca.logic_and(v185, v188)
    v190 = ca.logic_not(v189)
    v191 = ca.SX(2.0)
    v192 = ca.if_else(v190, v191, 0)
    v193 = i6[0]
    v194 = ca.fabs(v193)
    v195 = v194 < v2
    v196 = ca.logic_and(v7, v195)
    v197 = i6[1]
    v198 = ca.fabs(v197)
    v199 = v198 < v2
    v200 = ca.logic_and(v196, v199)
    v201 = i6[2]
    v202 = ca.fabs(v201)
    v203 = v202 < v2
    v204 = ca.logic_and(v200, v203)
    v205 = i6[3]
    v206 = ca.fabs(v205)
    v207 = v206 < v2
    v208 = ca.logic_and(v204, v207)
    v209 = i6[4]
    v210 = ca.fabs(v209)
    v211 = v210 < v2
    v212 = ca.logic_and(v208, v211)
    v213 = i6[5]
    v214 = ca.fabs(v213)
    v215 = v214 < v2
    v216 = ca.logic_and(v212, v215)
    v217 = i6[6]
    v218 = ca.fabs(v217)
    v219 = v218 < v2
    v220 = ca.logic_and(v216, v219)
    v221 = i6[7]
    v222 = ca.fabs(v221)
    v223 = v222 < v2
    v224 = ca.logic_and(v220, v223)
    v225 = i6[8]
    v226 = ca.fabs(v225)
    v227 = v226 < v2
    v228 = ca.logic_and(v224, v227)
    v229 = i6[9]
    v230 = ca.fabs(v229)
    v231 = v230 < v2
    v232 = ca.logic_and(v228, v231)
    v233 = i6[10]
    v234 = ca.fabs(v233)
    v235 = v234 < v2
    v236 = ca.logic_and(v232, v235)
    v237 = i6[11]
    v238 = ca.fabs(v237)
    v239 = v238 < v2
    v240 = ca.logic_and(v236, v239)
    v241 = i6[12]
    v242 = ca.fabs(v241)
    v243 = v242 < v2
    v244 = ca.logic_and(v240, v243)
    v245 = i6[13]
    v246 = ca.fabs(v245)
    v247 = v246 < v2
    v248 = ca.logic_and(v244, v247)
    v249 = i6[14]
    v250 = ca.fabs(v249)
    v251 = v250 < v2
    v252 = ca.logic_and(v248, v251)
    v253 = i6[15]
    v254 = ca.fabs(v253)
    v255 = v254 < v2
    v256 = ca.logic_and(v252, v255)
    v257 = i6[16]
    v258 = ca.fabs(v257)
    v259 = v258 < v2
    v260 = ca.logic_and(v256, v259)
    v261 = i6[17]
    v262 = ca.fabs(v261)
    v263 = v262 < v2
    v264 = ca.logic_and(v260, v263)
    v265 = i6[18]
    v266 = ca.fabs(v265)
    v267 = v266 < v2
    v268 = ca.logic_and(v264, v267)
    v269 = i6[19]
    v270 = ca.fabs(v269)
    v271 = v270 < v2
    v272 = ca.logic_and(v268, v271)
    v273 = i6[20]
    v274 = ca.fabs(v273)
    v275 = v274 < v2
    v276 = ca.logic_and(v272, v275)
    v277 = i6[21]
    v278 = ca.fabs(v277)
    v279 = v278 < v2
    v280 = ca.logic_and(v276, v279)
    v281 = i6[22]
    v282 = ca.fabs(v281)
    v283 = v282 < v2
    v284 = ca.logic_and(v280, v283)
    v285 = i6[23]
    v286 = ca.fabs(v285)
    v287 = v286 < v2
    v288 = ca.logic_and(v284, v287)
    v289 = i6[24]
    v290 = ca.fabs(v289)
    v291 = v290 < v2
    v292 = ca.logic_and(v288, v291)
    v293 = i6[25]
    v294 = ca.fabs(v293)
    v295 = v294 < v2
    v296 = ca.logic_and(v292, v295)
    v297 = i6[26]
    v298 = ca.fabs(v297)
    v299 = v298 < v2
    v300 = ca.logic_and(v296, v299)
    v301 = i6[27]
    v302 = ca.fabs(v301)
    v303 = v302 < v2
    v304 = ca.logic_and(v300, v303)
    v305 = i6[28]
    v306 = ca.fabs(v305)
    v307 = v306 < v2
    v308 = ca.logic_and(v304, v307)
    v309 = i6[29]
    v310 = ca.fabs(v309)
    v311 = v310 < v2
    v312 = ca.logic_and(v308, v311)
    v313 = i6[30]
    v314 = ca.fabs(v313)
    v315 = v314 < v2
    v316 = ca.logic_and(v312, v315)
    v317 = i6[31]
    v318 = ca.fabs(v317)
    v319 = v318 < v2
    v320 = ca.logic_and(v316, v319)
    v321 = i6[32]
    v322 = ca.fabs(v321)
    v323 = v322 < v2
    v324 = ca.logic_and(v320, v323)
    v325 = i6[33]
    v326 = ca.fabs(v325)
    v327 = v326 < v2
    v328 = ca.logic_and(v324, v327)
    v329 = i6[34]
    v330 = ca.fabs(v329)
    v331 = v330 < v2
    v332 = ca.logic_and(v328, v331)
    v333 = i6[35]
    v334 = ca.fabs(v333)
    v335 = v334 < v2
    v336 = ca.logic_and(v332, v335)
    v337 = i6[36]
    v338 = ca.fabs(v337)
    v339 = v338 < v2
    v340 = ca.logic_and(v336, v339)
    v341 = i6[37]
    v342 = ca.fabs(v341)
    v343 = v342 < v2
    v344 = ca.logic_and(v340, v343)
    v345 = i6[38]
    v346 = ca.fabs(v345)
    v347 = v346 < v2
    v348 = ca.logic_and(v344, v347)
    v349 = i6[39]
    v350 = ca.fabs(v349)
    v351 = v350 < v2
    v352 = ca.logic_and(v348, v351)
    v353 = i6[40]
    v354 = ca.fabs(v353)
    v355 = v354 < v2
    v356 = ca.logic_and(v352, v355)
    v357 = i6[41]
    v358 = ca.fabs(v357)
    v359 = v358 < v2
    v360 = ca.logic_and(v356, v359)
    v361 = i6[42]
    v362 = ca.fabs(v361)
    v363 = v362 < v2
    v364 = ca.logic_and(v360, v363)
    v365 = i6[43]
    v366 = ca.fabs(v365)
    v367 = v366 < v2
    v368 = ca.logic_and(v364, v367)
    v369 = i6[44]
    v370 = ca.fabs(v369)
    v371 = v370 < v2
    v372 = ca.logic_and(v368, v371)
    v373 = v372 != v7
    v374 = ca.SX(3.0)
    v375 = ca.if_else(v373, v374, 0)
    v376 = ca.if_else(v189, v375, 0)
    v377 = v192 + v376
    v378 = ca.if_else(v179, v377, 0)
    v379 = v181 + v378
    v380 = ca.if_else(v168, v379, 0)
    v381 = v171 + v380
    v382 = ca.if_else(v158, v381, 0)
    v383 = v161 + v382
    v384 = v383 == v7
    v385 = v383 == v191
    v386 = ca.logic_or(v384, v385)
    v387 = v383 == v374
    v388 = ca.logic_or(v386, v387)
    v389 = ca.logic_not(v388)
    v390 = ca.if_else(v389, v383, 0)
    v391 = v374 + v383
    v392 = ca.if_else(v388, v391, 0)
    v393 = v390 + v392
    v394 = ca.if_else(v145, v393, 0)
    v395 = v144 + v394
    v396 = v395 < v4
    v397 = ca.SX(float("nan"))
    v398 = ca.if_else(v396, v397, 0)
    v399 = ca.logic_not(v396)
    v400 = ca.if_else(v399, v182, 0)
    v401 = v398 + v400
    v403 = ca.if_else(v396, v397, 0)
    v404 = ca.logic_not(v396)
    v405 = i6[46]
    v406 = ca.if_else(v404, v405, 0)
    v407 = v403 + v406
    v409 = ca.if_else(v396, v397, 0)
    v410 = ca.logic_not(v396)
    v411 = i6[47]
    v412 = ca.if_else(v410, v411, 0)
    v413 = v409 + v412
    v415 = ca.if_else(v396, v397, 0)
    v416 = ca.logic_not(v396)
    v417 = i6[48]
    v418 = ca.if_else(v416, v417, 0)
    v419 = v415 + v418
    v421 = ca.if_else(v396, v397, 0)
    v422 = ca.logic_not(v396)
    v423 = i6[49]
    v424 = ca.if_else(v422, v423, 0)
    v425 = v421 + v424
    v427 = ca.if_else(v396, v397, 0)
    v428 = ca.logic_not(v396)
    v429 = i6[50]
    v430 = ca.if_else(v428, v429, 0)
    v431 = v427 + v430
    v433 = ca.if_else(v396, v397, 0)
    v434 = ca.logic_not(v396)
    v435 = i6[51]
    v436 = ca.if_else(v434, v435, 0)
    v437 = v433 + v436
    v439 = ca.if_else(v396, v397, 0)
    v440 = ca.logic_not(v396)
    v441 = i6[52]
    v442 = ca.if_else(v440, v441, 0)
    v443 = v439 + v442
    v445 = ca.if_else(v396, v397, 0)
    v446 = ca.logic_not(v396)
    v447 = i6[53]
    v448 = ca.if_else(v446, v447, 0)
    v449 = v445 + v448
    v451 = ca.if_else(v396, v397, 0)
    v452 = ca.logic_not(v396)
    v453 = i6[54]
    v454 = ca.if_else(v452, v453, 0)
    v455 = v451 + v454
    v457 = ca.if_else(v396, v397, 0)
    v458 = ca.logic_not(v396)
    v459 = i6[55]
    v460 = ca.if_else(v458, v459, 0)
    v461 = v457 + v460
    v463 = ca.if_else(v396, v397, 0)
    v464 = ca.logic_not(v396)
    v465 = i6[56]
    v466 = ca.if_else(v464, v465, 0)
    v467 = v463 + v466
    v469 = ca.if_else(v396, v397, 0)
    v470 = ca.logic_not(v396)
    v471 = i6[57]
    v472 = ca.if_else(v470, v471, 0)
    v473 = v469 + v472
    v475 = ca.if_else(v396, v397, 0)
    v476 = ca.logic_not(v396)
    v477 = i6[58]
    v478 = ca.if_else(v476, v477, 0)
    v479 = v475 + v478
    v481 = ca.if_else(v396, v397, 0)
    v482 = ca.logic_not(v396)
    v483 = ca.if_else(v482, v162, 0)
    v484 = v481 + v483
    v486 = ca.if_else(v396, v397, 0)
    v487 = ca.logic_not(v396)
    v488 = i6[60]
    v489 = ca.if_else(v487, v488, 0)
    v490 = v486 + v489
    v492 = ca.if_else(v396, v397, 0)
    v493 = ca.logic_not(v396)
    v494 = i6[61]
    v495 = ca.if_else(v493, v494, 0)
    v496 = v492 + v495
    v498 = ca.if_else(v396, v397, 0)
    v499 = ca.logic_not(v396)
    v500 = ca.if_else(v499, v172, 0)
    v501 = v498 + v500
    v503 = ca.if_else(v396, v397, 0)
    v504 = ca.logic_not(v396)
    v505 = i6[63]
    v506 = ca.if_else(v504, v505, 0)
    v507 = v503 + v506
    return ca.Function('flexjac_threed_api_estimate_3d_s2', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v401), ca.vertcat(v407), ca.vertcat(v413, v419, v425), ca.vertcat(v431, v437, v443), ca.vertcat(v449, v455, v461), ca.vertcat(v467, v473, v479), ca.vertcat(v484), ca.vertcat(v490), ca.vertcat(v496), ca.vertcat(v501), ca.vertcat(v507), ca.vertcat(v395)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11'])


def _build_flexjac_threed_api_lever_jacobian_3d_s0():
    """flexjac_threed_api_lever_jacobian_3d_s0: 14 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    v0 = i0[0]
    v2 = i0[1]
    v4 = i0[2]
    v6 = i1[0]
    v8 = i1[1]
    v10 = i1[2]
    v12 = i2[0]
    return ca.Function('flexjac_threed_api_lever_jacobian_3d_s0', [i0, i1, i2], [ca.vertcat(v0, v2, v4), ca.vertcat(v6, v8, v10), ca.vertcat(v12)], ['i0', 'i1', 'i2'], ['o0', 'o1', 'o2'])


def _build_flexjac_threed_api_lever_jacobian_3d_s1():
    """flexjac_threed_api_lever_jacobian_3d_s1: 36 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 18, 1)
    v0 = i3[0]
    v2 = i3[3]
    v4 = i3[6]
    v6 = i3[1]
    v8 = i3[4]
    v10 = i3[7]
    v12 = i3[2]
    v14 = i3[5]
    v16 = i3[8]
    v18 = i3[9]
    v20 = i3[12]
    v22 = i3[15]
    v24 = i3[10]
    v26 = i3[13]
    v28 = i3[16]
    v30 = i3[11]
    v32 = i3[14]
    v34 = i3[17]
    return ca.Function('flexjac_threed_api_lever_jacobian_3d_s1', [i0, i1, i2, i3], [ca.reshape(ca.vertcat(v0, v2, v4, v6, v8, v10, v12, v14, v16), 3, 3), ca.reshape(ca.vertcat(v18, v20, v22, v24, v26, v28, v30, v32, v34), 3, 3)], ['i0', 'i1', 'i2', 'i3'], ['o0', 'o1'])


def _build_flexjac_threed_api_forward_port_force_3d_s0():
    """flexjac_threed_api_forward_port_force_3d_s0: 24 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    v0 = i0[0]
    v2 = i0[1]
    v4 = i0[2]
    v6 = i1[0]
    v8 = i1[1]
    v10 = i1[2]
    v12 = i2[0]
    v14 = i2[1]
    v16 = i2[2]
    v18 = i3[0]
    v20 = i4[0]
    v22 = i5[0]
    return ca.Function('flexjac_threed_api_forward_port_force_3d_s0', [i0, i1, i2, i3, i4, i5], [ca.vertcat(v0, v2, v4), ca.vertcat(v6, v8, v10), ca.vertcat(v12, v14, v16), ca.vertcat(v18), ca.vertcat(v20), ca.vertcat(v22)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


def _build_flexjac_threed_api_forward_port_force_3d_s1():
    """flexjac_threed_api_forward_port_force_3d_s1: 32 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 13, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    v14 = i0[0]
    v16 = i0[1]
    v18 = i0[2]
    v20 = i6[7]
    v22 = i6[8]
    v24 = i6[9]
    v26 = i6[10]
    v28 = i6[11]
    v30 = i6[12]
    return ca.Function('flexjac_threed_api_forward_port_force_3d_s1', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2, v4, v6, v8, v10, v12), ca.vertcat(v14, v16, v18, v20, v22, v24, v26), ca.vertcat(v28), ca.vertcat(v30)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3'])


def _build_flexjac_threed_api_forward_tip_force_3d_s0():
    """flexjac_threed_api_forward_tip_force_3d_s0: 24 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    v0 = i0[0]
    v2 = i0[1]
    v4 = i0[2]
    v6 = i1[0]
    v8 = i1[1]
    v10 = i1[2]
    v12 = i2[0]
    v14 = i2[1]
    v16 = i2[2]
    v18 = i3[0]
    v20 = i4[0]
    v22 = i5[0]
    return ca.Function('flexjac_threed_api_forward_tip_force_3d_s0', [i0, i1, i2, i3, i4, i5], [ca.vertcat(v0, v2, v4), ca.vertcat(v6, v8, v10), ca.vertcat(v12, v14, v16), ca.vertcat(v18), ca.vertcat(v20), ca.vertcat(v22)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


def _build_flexjac_threed_api_forward_tip_force_3d_s1():
    """flexjac_threed_api_forward_tip_force_3d_s1: 32 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 13, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    v14 = i0[0]
    v16 = i0[1]
    v18 = i0[2]
    v20 = i6[7]
    v22 = i6[8]
    v24 = i6[9]
    v26 = i6[10]
    v28 = i6[11]
    v30 = i6[12]
    return ca.Function('flexjac_threed_api_forward_tip_force_3d_s1', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2, v4, v6, v8, v10, v12), ca.vertcat(v14, v16, v18, v20, v22, v24, v26), ca.vertcat(v28), ca.vertcat(v30)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3'])


_BUILDERS = {
    'flexjac_threed_api_flexion_jacobian_3d_s0': _build_flexjac_threed_api_flexion_jacobian_3d_s0,
    'flexjac_threed_api_flexion_jacobian_3d_s1': _build_flexjac_threed_api_flexion_jacobian_3d_s1,
    'flexjac_threed_api_flexion_jacobian_3d_s2': _build_flexjac_threed_api_flexion_jacobian_3d_s2,
    'flexjac_threed_api_flexion_jacobian_3d_s3': _build_flexjac_threed_api_flexion_jacobian_3d_s3,
    'flexjac_threed_api_flexion_jacobian_3d_s4': _build_flexjac_threed_api_flexion_jacobian_3d_s4,
    'flexjac_threed_api_flexion_jacobian_3d_s5': _build_flexjac_threed_api_flexion_jacobian_3d_s5,
    'flexjac_threed_api_estimate_3d_s0': _build_flexjac_threed_api_estimate_3d_s0,
    'flexjac_threed_api_estimate_3d_s1': _build_flexjac_threed_api_estimate_3d_s1,
    'flexjac_threed_api_estimate_3d_s2': _build_flexjac_threed_api_estimate_3d_s2,
    'flexjac_threed_api_lever_jacobian_3d_s0': _build_flexjac_threed_api_lever_jacobian_3d_s0,
    'flexjac_threed_api_lever_jacobian_3d_s1': _build_flexjac_threed_api_lever_jacobian_3d_s1,
    'flexjac_threed_api_forward_port_force_3d_s0': _build_flexjac_threed_api_forward_port_force_3d_s0,
    'flexjac_threed_api_forward_port_force_3d_s1': _build_flexjac_threed_api_forward_port_force_3d_s1,
    'flexjac_threed_api_forward_tip_force_3d_s0': _build_flexjac_threed_api_forward_tip_force_3d_s0,
    'flexjac_threed_api_forward_tip_force_3d_s1': _build_flexjac_threed_api_forward_tip_force_3d_s1,
}


def _stage(name):
    """The casadi.Function called name, rebuilt on the installed CasADi."""
    try:
        builder = _BUILDERS[name]
    except KeyError:
        raise KeyError(f"no function {name!r} here; known: {NAMES}") from None
    return builder()


# The named 3-D functions, composed as derive/threed/casadi_api.py composes them: each a chain
# of the stages above, a stage giving the arguments of one flat function of functions.py (beside
# this file), whose output joins the values the next stage reads (a stage without a flat
# function gives values itself); the last stage gives the named outputs.
RECIPES = {  # symbol: (inputs (name, rows, cols), steps (flat function or None, stage), last stage, output names)
    'flexjac_threed_api_flexion_jacobian_3d': ([('wrist_pose', 7, 1), ('tip_pose', 7, 1), ('length', 1, 1), ('port_hint', 3, 1), ('sign_hint', 3, 1), ('bending_tol', 1, 1)], [('flexjac_threed_pipeline_jacobian', 'flexjac_threed_api_flexion_jacobian_3d_s0'), ('flexjac_threed_pipeline', 'flexjac_threed_api_flexion_jacobian_3d_s1'), (None, 'flexjac_threed_api_flexion_jacobian_3d_s2'), ('flexjac_threed_pipeline', 'flexjac_threed_api_flexion_jacobian_3d_s3'), ('flexjac_threed_lever_jacobian', 'flexjac_threed_api_flexion_jacobian_3d_s4')], 'flexjac_threed_api_flexion_jacobian_3d_s5', ('J', 'W', 'W_registration', 'J_tip_held', 'W_tip_held', 'port_arc_length', 'port_force_over_ei', 'port_position', 'plane_normal', 'chord_direction', 'in_plane_normal', 'plane_residual', 'plane_definition', 'twist', 'slope_difference', 'port_deflection', 'status')),
    'flexjac_threed_api_estimate_3d': ([('wrist_pose', 7, 1), ('tip_pose', 7, 1), ('length', 1, 1), ('sign_hint', 3, 1), ('bending_tol', 1, 1)], [('flexjac_threed_pipeline_jacobian', 'flexjac_threed_api_estimate_3d_s0'), ('flexjac_threed_pipeline', 'flexjac_threed_api_estimate_3d_s1')], 'flexjac_threed_api_estimate_3d_s2', ('port_arc_length', 'port_force_over_ei', 'port_position', 'plane_normal', 'chord_direction', 'in_plane_normal', 'plane_residual', 'plane_definition', 'twist', 'slope_difference', 'port_deflection', 'status')),
    'flexjac_threed_api_lever_jacobian_3d': ([('wrist_position', 3, 1), ('port_position', 3, 1), ('length', 1, 1)], [('flexjac_threed_lever_jacobian', 'flexjac_threed_api_lever_jacobian_3d_s0')], 'flexjac_threed_api_lever_jacobian_3d_s1', ('J', 'W')),
    'flexjac_threed_api_forward_port_force_3d': ([('wrist_position', 3, 1), ('port_position', 3, 1), ('load_direction', 3, 1), ('force_over_ei', 1, 1), ('length', 1, 1), ('wrist_roll', 1, 1)], [('flexjac_threed_forward_port_force', 'flexjac_threed_api_forward_port_force_3d_s0')], 'flexjac_threed_api_forward_port_force_3d_s1', ('tip_pose', 'wrist_pose', 'port_arc_length', 'residual_eq18')),
    'flexjac_threed_api_forward_tip_force_3d': ([('wrist_position', 3, 1), ('port_position', 3, 1), ('load_direction', 3, 1), ('force_over_ei', 1, 1), ('length', 1, 1), ('wrist_roll', 1, 1)], [('flexjac_threed_forward_tip_force', 'flexjac_threed_api_forward_tip_force_3d_s0')], 'flexjac_threed_api_forward_tip_force_3d_s1', ('tip_pose', 'wrist_pose', 'port_arc_length', 'residual_eq18')),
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


def _list(out):
    return list(out) if isinstance(out, (list, tuple)) else [out]


def build(name):
    """The casadi.Function called name (a named function), rebuilt on the installed CasADi."""
    import casadi as ca

    try:
        inputs, steps, last, names_out = RECIPES[name]
    except KeyError:
        raise KeyError(f"no function {name!r} here; known: {sorted(RECIPES)}") from None
    ins = [ca.SX.sym(n, rows, cols) for n, rows, cols in inputs]
    values = list(ins)
    for flat, stage in steps:
        out = _list(_stage(stage)(*values))
        values += [_flat(flat)(*out)] if flat is not None else out
    outs = _list(_stage(last)(*values))
    return ca.Function(name, ins, outs, [n for n, _, _ in inputs], list(names_out))
