# compute linear/response: the linear lattice's kernel (test_linear_lattice:
# a driven chain against its analytic response); the small-amplitude limit
# of the time-domain drive (and not the strong one), serial = np 2; bad
# input, and 3d (an ERROR at the first output, from the gather).
granwave_kernel_test(test_linear_lattice)
granwave_deck_check(linear_response check_linear_response.py)
granwave_error_cases(linear_response linear_response.lmp
    "step_drive|fix drive is a step. the response is to a sine drive|drive=step"
    "nothing_free|Compute linear/response: no atom component is free|heldy=all|heldx=all")

granwave_error_cases(linear_3d linear_3d.lmp
    "response|Compute linear/response supports 2d only|compute=linear/response drive")
