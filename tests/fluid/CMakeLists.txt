# Tests of eunoe_fluid (issue 3). Each checks a physical or numerical fact.
