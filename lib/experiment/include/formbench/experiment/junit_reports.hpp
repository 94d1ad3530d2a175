#pragma once
// The JUnit reports CI reads (docs/ci.md): `formbench compare --junit FILE`, one test case per
// row of tables.csv, and `formbench claims --junit FILE`, one per claim.
#include "formbench/experiment/claims.hpp"
#include "formbench/experiment/compare.hpp"
#include "formbench/experiment/junit.hpp"

namespace formbench {

/// Case "TRUE_COST,ENVIRONMENT,METHOD" (classname formbench.compare) per compared row; a row that
/// moved fails, the message naming the row, both relative costs and the tolerance.
JUnitSuite comparison_to_junit(const TablesComparison& comparison);

/// Case "ID: TEXT" (classname formbench.claims) per claim; a claim that fails fails, required or
/// not (the exit code of `formbench claims` counts only required ones), the message giving its
/// value, bootstrap interval and threshold.
JUnitSuite claims_to_junit(const ClaimsReport& report);

}  // namespace formbench
