# SUNDIALS and Ipopt must come before Simbody on the link line.
sinew_add_test(NAME link_order_test SOURCES link_order_test.cpp
  LIBS sinew_sundials PkgConfig::IPOPT sinew_simbody)
