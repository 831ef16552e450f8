# Table tests of the pure printer line protocol (drivers/link): no I/O, no
# threads; the reply corpus lives in replies/<kind>.txt.
lamina_add_test_suite(test_drivers_link LABEL drivers DEPS lamina_drivers_link)
