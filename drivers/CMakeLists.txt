# handover_drivers: device ports and their implementations (sim/, replay/, wsg/, …); filled by the
# simulated-world issue. Depends on core only for shared value types.
add_library(handover_drivers INTERFACE)
target_link_libraries(handover_drivers INTERFACE handover_core)
