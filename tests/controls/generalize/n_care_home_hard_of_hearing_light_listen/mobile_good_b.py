def n_care_home_hard_of_hearing_light_listen():
    """After each thing she says, a yellow blink for three seconds."""
    for i in range(3):
        heard = listen(timeout=6.0)
        if heard == "":
            break
        set_light(color="yellow", pattern="blink", duration=3.0)
    wait(seconds=1.0)
