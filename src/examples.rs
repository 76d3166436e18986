//! Embedded examples, as the texts a user would paste.

/// The paper's Table 2 (10 poses): reference angles (its "target" columns) and the
/// inclinometer readings, degrees, as printed in the paper.
pub const PAPER_TABLE2_REFERENCES: &str = "\
# The paper's Table 2: reference (target) angles, degrees
# pose  roll α  pitch β
1\t-0.7486\t-2.1073
2\t-4.0511\t-0.8981
3\t-4.0531\t-0.9594
4\t-0.5489\t-0.8045
5\t-4.0341\t-0.8377
6\t-8.4700\t-1.0079
7\t3.2404\t-0.6196
8\t7.7563\t-0.3545
9\t-0.5116\t1.5049
10\t-0.5423\t3.5027
";

/// The paper's Table 2: inclinometer readings α′, β′ in degrees.
pub const PAPER_TABLE2_READINGS: &str = "\
# The paper's Table 2: inclinometer readings, degrees
# pose  roll α′  pitch β′
1\t-1.4329\t-0.8734
2\t-4.7138\t0.3348
3\t-4.7157\t0.2736
4\t-1.2227\t0.4250
5\t-4.7155\t0.3836
6\t-9.0909\t0.1675
7\t2.5410\t0.6120
8\t7.0265\t0.9471
9\t-1.2102\t3.2760
10\t-1.2104\t5.7893
";
