# Every file README.md and docs/ cite exists in the repository (tests/docs/doc_refs_test.py says
# what counts as a citation); the self-test checks the checker on planted dangling references.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
get_filename_component(formbench_repo_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_test(NAME doc_refs
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/doc_refs_test.py ${formbench_repo_root})
add_test(NAME doc_refs_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/doc_refs_test.py --self-test)
set_tests_properties(doc_refs doc_refs_self_test PROPERTIES LABELS docs TIMEOUT 60 SKIP_RETURN_CODE 77)
# No string comparison with a registered name (true cost, method kind, basis function) or the
# tables' ALL / TOTAL outside the registries and serialisers (docs/architecture.md, "Registries").
add_test(NAME name_dispatch
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/name_dispatch_test.py
                 --formbench $<TARGET_FILE:formbench> ${formbench_repo_root})
add_test(NAME name_dispatch_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/name_dispatch_test.py --self-test)
set_tests_properties(name_dispatch name_dispatch_self_test PROPERTIES LABELS docs TIMEOUT 60)
