md_m,hook_load_kN
1000,500
