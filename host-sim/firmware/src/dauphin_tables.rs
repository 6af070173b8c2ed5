// Boundary tables generated on the ground by host-sim (do not edit).
// command: host-sim boundary --rotor dauphin --preset calibrated --emit rust --name VRS_BOUNDARY_TABLES --out host-sim/firmware/src/dauphin_tables.rs
// rotor: dauphin
// preset: calibrated
// envelope: mass_kg 2000.0..5500.0, density_kg_m3 0.7..1.4, load_factor 0.8..1.5, rotor_speed_fraction 0.95..1.05
// C_T range: 0.0024495383 .. 0.030858831 (from the envelope: mass 2000..5500 kg, density 0.7..1.4 kg/m3, load factor 0.8..1.5, rotor speed 0.95..1.05 x 36.65 rad/s; 16 nodes, uniform in sqrt(C_T))
// generator: vrs-ground 0.1.0
// CRC-32 (IEEE) of the contents: 0xaec18a2f

use vrs_monitor::BoundaryTables;

/// The boundary tables (see the header; the layout: `vrs_monitor::BoundaryTables`).
#[rustfmt::skip]
pub static VRS_BOUNDARY_TABLES: BoundaryTables = BoundaryTables::from_words([
    // header: magic "VRSB", layout version 3, 16 C_T nodes, 12 mu_bar nodes
    0x42535256, 0x00000003, 0x00000010, 0x0000000c,
    // rotor: radius_m 5.6, blades 4, solidity 0.083, lift_slope_per_rad 5.73, twist_rad -0.17802359, rotor_speed_rad_s 36.65
    0x40b33333, 0x00000004, 0x3da9fbe7, 0x40b75c29, 0xbe364bd1, 0x4212999a,
    // constants: k_gamma, nu_peak, eta_peak, core_radius, spacing_factor, axial_strength, in_plane_age_offset, in_plane_transport = 0.20003, 3.1659, -1.73107, 0.0512, 2.26753, 0.9992, 0.5, 1.0
    0x3e4cd4aa, 0x404a9e1b, 0xbfdd93b4, 0x3d51b717, 0x40111f36, 0x3f7fcb92, 0x3f000000, 0x3f800000,
    // C_T at the nodes: 0.0024495383, 0.0033529208, 0.0043978128, 0.0055842157, 0.0069121285, 0.008381551, 0.009992484, 0.011744927, 0.01363888, 0.015674343, 0.017851315, 0.0201698, 0.022629792, 0.025231296, 0.02797431, 0.030858831
    0x3b20886f, 0x3b5bbcad, 0x3b901b87, 0x3bb6fbcc, 0x3be27f23, 0x3c0952c6, 0x3c23b784, 0x3c406dcb,
    0x3c5f759c, 0x3c80677b, 0x3c923cec, 0x3ca53b23, 0x3cb9621d, 0x3cceb1dd, 0x3ce52a61, 0x3cfccba9,
    // Warning (N = 2) at C_T 0.0024495383: mu_bar_max 0.6455688, closes; (entry, exit) per mu_bar node, eta_entry -0.49805, -0.49866, -0.50232, -0.51074, -0.52563, -0.54773, -0.57776, -0.61572, -0.66162, -0.71460, -0.77466, -0.84204; eta_exit -1.40112, -1.39917, -1.38794, -1.36353, -1.32593, -1.27625, -1.21497, -1.14465, -1.06909, -0.99158, -0.91492, -0.84204
    0x3f2543ff, 0x00000001, 0xd32af010, 0xd33af00b, 0xd396efed, 0xd45eefa8, 0xd592ef2e, 0xd729ee79,
    0xd91fed83, 0xdb5fec4c, 0xddcaead4, 0xe045e922, 0xe2b9e736, 0xe50ee50e,
    // Warning (N = 2) at C_T 0.0033529208: mu_bar_max 0.65909415, closes; (entry, exit) per mu_bar node, eta_entry -0.50793, -0.50842, -0.51184, -0.51990, -0.53430, -0.55591, -0.58484, -0.62170, -0.66589, -0.71802, -0.77551, -0.84216; eta_exit -1.43066, -1.42822, -1.41406, -1.38440, -1.34094, -1.28552, -1.21936, -1.14563, -1.06787, -0.98987, -0.91431, -0.84216
    0x3f28ba65, 0x00000001, 0xd238efbf, 0xd24cefbb, 0xd2c0ef9f, 0xd3b3ef5d, 0xd517eee7, 0xd6ddee36,
    0xd8fbed49, 0xdb57ec1b, 0xddd4eab1, 0xe053e906, 0xe2bee72f, 0xe50de50d,
    // Warning (N = 2) at C_T 0.0043978128: mu_bar_max 0.6675659, closes; (entry, exit) per mu_bar node, eta_entry -0.51733, -0.51782, -0.52100, -0.52856, -0.54211, -0.56262, -0.59094, -0.62659, -0.66968, -0.72009, -0.77612, -0.84082; eta_exit -1.45105, -1.44800, -1.43091, -1.39636, -1.34814, -1.28796, -1.21838, -1.14221, -1.06348, -0.98572, -0.91125, -0.84082
    0x3f2ae599, 0x00000001, 0xd191ef72, 0xd1aaef6e, 0xd236ef54, 0xd351ef16, 0xd4dceea7, 0xd6c9edff,
    0xd903ed17, 0xdb73ebf3, 0xddf8ea92, 0xe075e8f5, 0xe2d7e72a, 0xe518e518,
    // Warning (N = 2) at C_T 0.0055842157: mu_bar_max 0.67264396, closes; (entry, exit) per mu_bar node, eta_entry -0.52515, -0.52576, -0.52881, -0.53625, -0.54919, -0.56897, -0.59631, -0.63086, -0.67273, -0.72144, -0.77673, -0.83899; eta_exit -1.46545, -1.46179, -1.44177, -1.40295, -1.35034, -1.28662, -1.21436, -1.13660, -1.05762, -0.98059, -0.90735, -0.83899
    0x3f2c3265, 0x00000001, 0xd11bef32, 0xd139ef2d, 0xd1ddef14, 0xd31beed7, 0xd4caee6d, 0xd6d4edcb,
    0xd924eceb, 0xdba1ebd0, 0xde28ea79, 0xe09fe8ea, 0xe2f7e725, 0xe527e527,
    // Warning (N = 2) at C_T 0.0069121285: mu_bar_max 0.6752319, closes; (entry, exit) per mu_bar node, eta_entry -0.53210, -0.53259, -0.53552, -0.54272, -0.55542, -0.57458, -0.60107, -0.63464, -0.67517, -0.72266, -0.77612, -0.83545; eta_exit -1.47607, -1.47168, -1.44873, -1.40601, -1.34949, -1.28284, -1.20850, -1.13000, -1.05127, -0.97522, -0.90344, -0.83545
    0x3f2cdbff, 0x00000001, 0xd0c4eef9, 0xd0e8eef5, 0xd1a4eedd, 0xd302eea2, 0xd4d1ee3a, 0xd6f3ed9d,
    0xd954ecc4, 0xdbd7ebb1, 0xde5cea65, 0xe0cbe8e0, 0xe317e72a, 0xe544e544,
    // Warning (N = 2) at C_T 0.008381551: mu_bar_max 0.6759155, closes; (entry, exit) per mu_bar node, eta_entry -0.53821, -0.53870, -0.54150, -0.54846, -0.56091, -0.57947, -0.60522, -0.63794, -0.67712, -0.72339, -0.77515, -0.83606; eta_exit -1.48389, -1.47900, -1.45300, -1.40662, -1.34680, -1.27771, -1.20203, -1.12317, -1.04480, -0.96997, -0.89990, -0.83606
    0x3f2d08cc, 0x00000001, 0xd084eec7, 0xd0aceec3, 0xd181eeac, 0xd2fdee73, 0xd4e7ee0d, 0xd71ded75,
    0xd989eca2, 0xdc0feb96, 0xde91ea55, 0xe0f6e8da, 0xe334e732, 0xe53fe53f,
    // Warning (N = 2) at C_T 0.009992484: mu_bar_max 0.67528075, closes; (entry, exit) per mu_bar node, eta_entry -0.54382, -0.54431, -0.54700, -0.55371, -0.56567, -0.58374, -0.60889, -0.64075, -0.67883, -0.72375, -0.77466, -0.83350; eta_exit -1.48999, -1.48438, -1.45557, -1.40576, -1.34290, -1.27173, -1.19507, -1.11609, -1.03857, -0.96472, -0.89661, -0.83350
    0x3f2cdf33, 0x00000001, 0xd052ee99, 0xd080ee95, 0xd16cee7f, 0xd304ee48, 0xd507ede6, 0xd74eed52,
    0xd9c2ec84, 0xdc49eb7f, 0xdec4ea47, 0xe121e8d7, 0xe34fe736, 0xe554e554,
    // Warning (N = 2) at C_T 0.011744927: mu_bar_max 0.67384034, closes; (entry, exit) per mu_bar node, eta_entry -0.54895, -0.54932, -0.55200, -0.55835, -0.56995, -0.58752, -0.61206, -0.64319, -0.68054, -0.72424, -0.77441, -0.83032; eta_exit -1.49475, -1.48840, -1.45667, -1.40356, -1.33826, -1.26526, -1.18774, -1.10889, -1.03210, -0.95947, -0.89282, -0.83032
    0x3f2c80cd, 0x00000001, 0xd02bee6f, 0xd05fee6c, 0xd163ee56, 0xd316ee22, 0xd52dedc3, 0xd783ed33,
    0xd9feec6a, 0xdc84eb6b, 0xdef9ea39, 0xe14ce8d3, 0xe36ee738, 0xe56ee56e,
    // Warning (N = 2) at C_T 0.01363888: mu_bar_max 0.6718139, closes; (entry, exit) per mu_bar node, eta_entry -0.55383, -0.55420, -0.55664, -0.56287, -0.57385, -0.59106, -0.61499, -0.64539, -0.68225, -0.72461, -0.77393, -0.82837; eta_exit -1.49854, -1.49146, -1.45691, -1.40063, -1.33289, -1.25842, -1.18042, -1.10168, -1.02576, -0.95435, -0.88879, -0.82837
    0x3f2bfbff, 0x00000001, 0xd00cee47, 0xd046ee44, 0xd161ee30, 0xd32eedfd, 0xd559eda3, 0xd7bbed16,
    0xda3aec52, 0xdcbfeb59, 0xdf2dea2b, 0xe176e8d0, 0xe38fe73c, 0xe57ee57e,
    // Warning (N = 2) at C_T 0.015674343: mu_bar_max 0.66929924, closes; (entry, exit) per mu_bar node, eta_entry -0.55823, -0.55859, -0.56091, -0.56702, -0.57764, -0.59436, -0.61768, -0.64758, -0.68372, -0.72510, -0.77332, -0.82556; eta_exit -1.50159, -1.49377, -1.45642, -1.39709, -1.32715, -1.25146, -1.17310, -1.09473, -1.01965, -0.94946, -0.88525, -0.82556
    0x3f2b5732, 0x00000001, 0xcff3ee23, 0xd033ee20, 0xd165ee0d, 0xd34beddb, 0xd588ed84, 0xd7f4ecfb,
    0xda76ec3c, 0xdcf8eb47, 0xdf5fea1f, 0xe19ee8cc, 0xe3ace741, 0xe595e595,
    // Warning (N = 2) at C_T 0.017851315: mu_bar_max 0.66641843, closes; (entry, exit) per mu_bar node, eta_entry -0.56201, -0.56238, -0.56482, -0.57080, -0.58118, -0.59753, -0.62024, -0.64966, -0.68494, -0.72559, -0.77271, -0.82117; eta_exit -1.50415, -1.49548, -1.45544, -1.39331, -1.32129, -1.24463, -1.16577, -1.08789, -1.01392, -0.94495, -0.88208, -0.82117
    0x3f2a9a66, 0x00000001, 0xcfdeee04, 0xd025ee01, 0xd16deded, 0xd36aedbc, 0xd5b8ed67, 0xd82cece1,
    0xdab2ec27, 0xdd30eb36, 0xdf8eea15, 0xe1c3e8c8, 0xe3c6e746, 0xe5b9e5b9,
    // Warning (N = 2) at C_T 0.0201698: mu_bar_max 0.663269, closes; (entry, exit) per mu_bar node, eta_entry -0.56531, -0.56580, -0.56812, -0.57410, -0.58447, -0.60046, -0.62268, -0.65149, -0.68616, -0.72607, -0.77222, -0.82068; eta_exit -1.50623, -1.49683, -1.45398, -1.38916, -1.31531, -1.23767, -1.15869, -1.08130, -1.00830, -0.94055, -0.87915, -0.82068
    0x3f29cbff, 0x00000001, 0xcfcdede9, 0xd01aede5, 0xd179edd2, 0xd38ceda1, 0xd5e9ed4c, 0xd865ecc9,
    0xdaecec13, 0xdd66eb27, 0xdfbcea0b, 0xe1e7e8c4, 0xe3dee74a, 0xe5bde5bd,
    // Warning (N = 2) at C_T 0.022629792: mu_bar_max 0.65987545, closes; (entry, exit) per mu_bar node, eta_entry -0.56836, -0.56873, -0.57104, -0.57703, -0.58752, -0.60315, -0.62488, -0.65308, -0.68713, -0.72644, -0.77161, -0.81970; eta_exit -1.50793, -1.49780, -1.45215, -1.38477, -1.30933, -1.23096, -1.15186, -1.07507, -1.00293, -0.93652, -0.87634, -0.81970
    0x3f28ed99, 0x00000001, 0xcfbfedd0, 0xd012edcd, 0xd188edba, 0xd3b0ed89, 0xd61aed33, 0xd89cecb3,
    0xdb24ec01, 0xdd99eb1a, 0xdfe8ea03, 0xe208e8c1, 0xe3f5e74f, 0xe5c5e5c5,
    // Warning (N = 2) at C_T 0.025231296: mu_bar_max 0.6562866, closes; (entry, exit) per mu_bar node, eta_entry -0.57129, -0.57166, -0.57397, -0.57971, -0.59021, -0.60571, -0.62695, -0.65466, -0.68823, -0.72693, -0.77112, -0.81909; eta_exit -1.50940, -1.49841, -1.45020, -1.38037, -1.30334, -1.22424, -1.14526, -1.06909, -0.99792, -0.93274, -0.87378, -0.81909
    0x3f280266, 0x00000001, 0xcfb3edb8, 0xd00dedb5, 0xd198eda2, 0xd3d4ed73, 0xd64bed1d, 0xd8d3ec9e,
    0xdb5aebf0, 0xddcaeb0d, 0xe011e9fa, 0xe227e8bd, 0xe40ae753, 0xe5cae5ca,
    // Warning (N = 2) at C_T 0.02797431: mu_bar_max 0.6526001, closes; (entry, exit) per mu_bar node, eta_entry -0.57410, -0.57446, -0.57678, -0.58240, -0.59265, -0.60803, -0.62903, -0.65613, -0.68933, -0.72729, -0.77075, -0.81787; eta_exit -1.51074, -1.49890, -1.44800, -1.37585, -1.29749, -1.21777, -1.13892, -1.06348, -0.99304, -0.92908, -0.87109, -0.81787
    0x3f2710cd, 0x00000001, 0xcfa8eda1, 0xd009ed9e, 0xd1aaed8b, 0xd3f9ed5d, 0xd67bed09, 0xd908ec8b,
    0xdb8eebdf, 0xddf8eb01, 0xe039e9f1, 0xe245e8ba, 0xe420e756, 0xe5d4e5d4,
    // Warning (N = 2) at C_T 0.030858831: mu_bar_max 0.64881593, closes; (entry, exit) per mu_bar node, eta_entry -0.57678, -0.57715, -0.57947, -0.58496, -0.59485, -0.61023, -0.63098, -0.65771, -0.69031, -0.72766, -0.77051, -0.81750; eta_exit -1.51172, -1.49915, -1.44568, -1.37134, -1.29163, -1.21143, -1.13281, -1.05798, -0.98853, -0.92554, -0.86865, -0.81750
    0x3f2618cd, 0x00000001, 0xcfa0ed8b, 0xd007ed88, 0xd1bded75, 0xd41eed48, 0xd6abecf7, 0xd93cec79,
    0xdbc0ebcf, 0xde25eaf4, 0xe05ee9e9, 0xe262e8b7, 0xe434e758, 0xe5d7e5d7,
    // Caution (N = 3) at C_T 0.0024495383: mu_bar_max 0.9986206, closes; (entry, exit) per mu_bar node, eta_entry -0.22375, -0.22498, -0.23254, -0.25049, -0.28064, -0.32361, -0.37891, -0.44519, -0.52002, -0.60193, -0.68787, -0.77930; eta_exit -1.61011, -1.60864, -1.59912, -1.57446, -1.52405, -1.43860, -1.32556, -1.20361, -1.08606, -0.97693, -0.87610, -0.77930
    0x3f7fa59a, 0x00000001, 0xcc7af8d7, 0xcc86f8cd, 0xccd4f88f, 0xcd9ef7fc, 0xcf3bf705, 0xd1f7f5a5,
    0xd595f3e0, 0xd97cf1c1, 0xdd3fef5c, 0xe0bdecbd, 0xe3f7e9fd, 0xe710e710,
    // Caution (N = 3) at C_T 0.0033529208: mu_bar_max 0.9778687, closes; (entry, exit) per mu_bar node, eta_entry -0.25952, -0.26062, -0.26758, -0.28406, -0.31226, -0.35242, -0.40430, -0.46680, -0.53772, -0.61560, -0.69775, -0.78674; eta_exit -1.62866, -1.62695, -1.61621, -1.58936, -1.53674, -1.44971, -1.33435, -1.20923, -1.08923, -0.97974, -0.88013, -0.78674
    0x3f7a559a, 0x00000001, 0xcbe2f7b2, 0xcbf0f7a9, 0xcc48f770, 0xcd24f6e9, 0xced3f602, 0xd19cf4b9,
    0xd54df310, 0xd94ef110, 0xdd25eecb, 0xe0a6ec4d, 0xe3d6e9ac, 0xe6d3e6d3,
    // Caution (N = 3) at C_T 0.0043978128: mu_bar_max 0.9584839, closes; (entry, exit) per mu_bar node, eta_entry -0.28906, -0.29016, -0.29663, -0.31189, -0.33801, -0.37573, -0.42493, -0.48413, -0.55151, -0.62573, -0.70447, -0.79211; eta_exit -1.64319, -1.64111, -1.62927, -1.60034, -1.54553, -1.45630, -1.33838, -1.21057, -1.08923, -0.97974, -0.88171, -0.79211
    0x3f755f33, 0x00000001, 0xcb6bf6c0, 0xcb7cf6b7, 0xcbddf682, 0xcccaf605, 0xce8bf52f, 0xd166f3fa,
    0xd52cf267, 0xd943f082, 0xdd25ee5a, 0xe0a6ebfa, 0xe3c9e975, 0xe6a7e6a7,
    // Caution (N = 3) at C_T 0.0055842157: mu_bar_max 0.9402222, closes; (entry, exit) per mu_bar node, eta_entry -0.31396, -0.31494, -0.32092, -0.33508, -0.35962, -0.39502, -0.44177, -0.49817, -0.56262, -0.63342, -0.70972, -0.79346; eta_exit -1.65466, -1.65247, -1.63940, -1.60864, -1.55127, -1.45923, -1.33875, -1.20898, -1.08691, -0.97815, -0.88232, -0.79346
    0x3f70b267, 0x00000001, 0xcb0df5f4, 0xcb1ff5ec, 0xcb8af5bb, 0xcc86f547, 0xce5cf47e, 0xd14ef35c,
    0xd529f1dd, 0xd950f00f, 0xdd38edff, 0xe0b3ebbb, 0xe3c4e94a, 0xe69ce69c,
    // Caution (N = 3) at C_T 0.0069121285: mu_bar_max 0.9232057, closes; (entry, exit) per mu_bar node, eta_entry -0.33545, -0.33630, -0.34192, -0.35522, -0.37817, -0.41187, -0.45618, -0.51025, -0.57202, -0.64001, -0.71387, -0.79407; eta_exit -1.66382, -1.66138, -1.64746, -1.61462, -1.55444, -1.45923, -1.33594, -1.20483, -1.08276, -0.97522, -0.88135, -0.79407
    0x3f6c5735, 0x00000001, 0xcac2f544, 0xcad6f53d, 0xcb48f50f, 0xcc55f4a2, 0xce42f3e6, 0xd14ef2d2,
    0xd540f167, 0xd972efac, 0xdd5aedb2, 0xe0cbeb85, 0xe3cce928, 0xe697e697,
    // Caution (N = 3) at C_T 0.008381551: mu_bar_max 0.9072388, closes; (entry, exit) per mu_bar node, eta_entry -0.35388, -0.35474, -0.36011, -0.37268, -0.39453, -0.42651, -0.46875, -0.52075, -0.58020, -0.64575, -0.71716, -0.79443; eta_exit -1.67139, -1.66882, -1.65381, -1.61902, -1.55542, -1.45654, -1.33069, -1.19897, -1.07727, -0.97156, -0.87964, -0.79443
    0x3f6840cd, 0x00000001, 0xca84f4ad, 0xca99f4a6, 0xcb14f47a, 0xcc31f413, 0xce3af360, 0xd164f25a,
    0xd56bf100, 0xd9a2ef56, 0xdd87ed6f, 0xe0e9eb56, 0xe3dae90d, 0xe694e694,
    // Caution (N = 3) at C_T 0.009992484: mu_bar_max 0.89207774, closes; (entry, exit) per mu_bar node, eta_entry -0.37036, -0.37122, -0.37610, -0.38794, -0.40881, -0.43933, -0.47986, -0.52979, -0.58728, -0.65076, -0.71973, -0.79468; eta_exit -1.67761, -1.67480, -1.65894, -1.62195, -1.55469, -1.45190, -1.32373, -1.19189, -1.07153, -0.96741, -0.87769, -0.79468
    0x3f645f35, 0x00000001, 0xca51f426, 0xca68f41f, 0xcaeaf3f7, 0xcc19f396, 0xce40f2eb, 0xd18af1f1,
    0xd5a4f0a5, 0xd9dcef0c, 0xddb6ed35, 0xe10beb2d, 0xe3eae8f8, 0xe692e692,
    // Caution (N = 3) at C_T 0.011744927: mu_bar_max 0.8776246, closes; (entry, exit) per mu_bar node, eta_entry -0.38501, -0.38586, -0.39050, -0.40161, -0.42139, -0.45081, -0.48975, -0.53784, -0.59351, -0.65515, -0.72205, -0.79504; eta_exit -1.68274, -1.67981, -1.66296, -1.62378, -1.55249, -1.44556, -1.31555, -1.18420, -1.06543, -0.96313, -0.87549, -0.79504
    0x3f60ac01, 0x00000001, 0xca27f3ae, 0xca3ff3a7, 0xcac9f381, 0xcc0af326, 0xce52f284, 0xd1bef193,
    0xd5e7f054, 0xda1beeca, 0xdde8ed02, 0xe12eeb09, 0xe3fce8e5, 0xe68fe68f,
    // Caution (N = 3) at C_T 0.01363888: mu_bar_max 0.8637573, closes; (entry, exit) per mu_bar node, eta_entry -0.39807, -0.39880, -0.40332, -0.41394, -0.43286, -0.46118, -0.49866, -0.54492, -0.59924, -0.65906, -0.72400, -0.79553; eta_exit -1.68713, -1.68408, -1.66638, -1.62463, -1.54883, -1.43787, -1.30676, -1.17615, -1.05920, -0.95898, -0.87329, -0.79553
    0x3f5d1f33, 0x00000001, 0xca03f343, 0xca1cf33d, 0xcaadf318, 0xcc03f2c1, 0xce70f226, 0xd1fdf13e,
    0xd62ff00b, 0xda5dee90, 0xde1becd3, 0xe150eae9, 0xe40ee8d5, 0xe68be68b,
    // Caution (N = 3) at C_T 0.015674343: mu_bar_max 0.85042727, closes; (entry, exit) per mu_bar node, eta_entry -0.40979, -0.41040, -0.41479, -0.42505, -0.44312, -0.47046, -0.50671, -0.55164, -0.60449, -0.66248, -0.72583, -0.79126; eta_exit -1.69092, -1.68774, -1.66895, -1.62451, -1.54419, -1.42957, -1.29749, -1.16809, -1.05298, -0.95496, -0.87109, -0.79126
    0x3f59b59a, 0x00000001, 0xc9e4f2e3, 0xc9fef2de, 0xca98f2ba, 0xcc04f266, 0xce96f1d2, 0xd241f0f2,
    0xd67befc9, 0xda9fee59, 0xde4eeca8, 0xe171eacd, 0xe420e8c6, 0xe6aee6ae,
    // Caution (N = 3) at C_T 0.017851315: mu_bar_max 0.8376343, closes; (entry, exit) per mu_bar node, eta_entry -0.42004, -0.42065, -0.42505, -0.43506, -0.45264, -0.47888, -0.51428, -0.55774, -0.60913, -0.66565, -0.72766, -0.79126; eta_exit -1.69409, -1.69080, -1.67114, -1.62378, -1.53870, -1.42053, -1.28796, -1.15991, -1.04675, -0.95081, -0.86938, -0.79126
    0x3f566f34, 0x00000001, 0xc9caf28f, 0xc9e5f28a, 0xca86f266, 0xcc0af214, 0xcec3f184, 0xd28bf0ad,
    0xd6c9ef8b, 0xdae2ee27, 0xde81ec82, 0xe193eab3, 0xe42ee8b7, 0xe6aee6ae,
    // Caution (N = 3) at C_T 0.0201698: mu_bar_max 0.8253053, closes; (entry, exit) per mu_bar node, eta_entry -0.42920, -0.42981, -0.43396, -0.44409, -0.46118, -0.48669, -0.52100, -0.56348, -0.61340, -0.66858, -0.72949, -0.79114; eta_exit -1.69690, -1.69348, -1.67285, -1.62231, -1.53235, -1.41125, -1.27844, -1.15186, -1.04077, -0.94678, -0.86755, -0.79114
    0x3f534735, 0x00000001, 0xc9b3f244, 0xc9cff23f, 0xca78f21d, 0xcc16f1ca, 0xcef7f13e, 0xd2d7f06d,
    0xd717ef54, 0xdb24edf8, 0xdeb2ec5f, 0xe1b4ea9b, 0xe43de8a8, 0xe6afe6af,
    // Caution (N = 3) at C_T 0.022629792: mu_bar_max 0.8133667, closes; (entry, exit) per mu_bar node, eta_entry -0.43762, -0.43835, -0.44238, -0.45215, -0.46912, -0.49377, -0.52722, -0.56873, -0.61743, -0.67151, -0.73120, -0.79126; eta_exit -1.69934, -1.69580, -1.67407, -1.62024, -1.52563, -1.40173, -1.26904, -1.14404, -1.03503, -0.94287, -0.86560, -0.79126
    0x3f5038cd, 0x00000001, 0xc99ff1ff, 0xc9bcf1f9, 0xca6ef1d8, 0xcc27f188, 0xcf2ef0fd, 0xd325f033,
    0xd764ef21, 0xdb64edcd, 0xdee1ec3e, 0xe1d4ea83, 0xe44de89a, 0xe6aee6ae,
    // Caution (N = 3) at C_T 0.025231296: mu_bar_max 0.8017701, closes; (entry, exit) per mu_bar node, eta_entry -0.44580, -0.44629, -0.45020, -0.45972, -0.47632, -0.50049, -0.53308, -0.57361, -0.62122, -0.67419, -0.73291, -0.79175; eta_exit -1.70154, -1.69775, -1.67505, -1.61768, -1.51855, -1.39221, -1.25989, -1.13660, -1.02954, -0.93933, -0.86365, -0.79175
    0x3f4d40ce, 0x00000001, 0xc98df1bc, 0xc9acf1b8, 0xca66f198, 0xcc3cf14a, 0xcf68f0c2, 0xd373effc,
    0xd7afeef1, 0xdba1eda5, 0xdf0eec1f, 0xe1f1ea6d, 0xe45de88c, 0xe6aae6aa,
    // Caution (N = 3) at C_T 0.02797431: mu_bar_max 0.7904663, closes; (entry, exit) per mu_bar node, eta_entry -0.45337, -0.45398, -0.45764, -0.46680, -0.48291, -0.50671, -0.53857, -0.57812, -0.62476, -0.67676, -0.73425, -0.79211; eta_exit -1.70349, -1.69958, -1.67578, -1.61475, -1.51111, -1.38293, -1.25098, -1.12952, -1.02441, -0.93616, -0.86182, -0.79211
    0x3f4a5c00, 0x00000001, 0xc97df17e, 0xc99df179, 0xca60f15b, 0xcc54f110, 0xcfa5f08c, 0xd3bfefc9,
    0xd7f8eec4, 0xdbdbed80, 0xdf38ec02, 0xe20bea58, 0xe46ce881, 0xe6a7e6a7,
    // Caution (N = 3) at C_T 0.030858831: mu_bar_max 0.77948, closes; (entry, exit) per mu_bar node, eta_entry -0.46057, -0.46106, -0.46472, -0.47351, -0.48914, -0.51257, -0.54370, -0.58252, -0.62817, -0.67932, -0.73572, -0.79346; eta_exit -1.70520, -1.70105, -1.67615, -1.61145, -1.50366, -1.37378, -1.24243, -1.12256, -1.01941, -0.93311, -0.85974, -0.79346
    0x3f478c00, 0x00000001, 0xc96ff143, 0xc991f13f, 0xca5df121, 0xcc6ff0d9, 0xcfe2f059, 0xd40aef99,
    0xd83eee9a, 0xdc14ed5c, 0xdf61ebe6, 0xe224ea43, 0xe47de875, 0xe69ce69c,
    // Johnson 2005 zero-damping region (published constants, every C_T): mu_bar_max 0.95; eta_entry -0.44995, -0.45044, -0.45312, -0.45972, -0.47083, -0.48767, -0.51074, -0.54138, -0.58167, -0.63562, -0.71497, -0.97498; eta_exit -1.50000, -1.49670, -1.47668, -1.43176, -1.36218, -1.27563, -1.18384, -1.10022, -1.03528, -0.99487, -0.97766, -0.97498
    0x3f733333, 0x00000001, 0xd000f19a, 0xd01bf196, 0xd0bff180, 0xd22ff14a, 0xd469f0ef, 0xd72ef065,
    0xda1eefa8, 0xdccbeead, 0xdedfed63, 0xe02aeba9, 0xe0b7e91f, 0xe0cde0cd,
    // CRC-32
    0xaec18a2f,
]);
