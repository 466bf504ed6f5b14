def i_back_75cm_red_twice_no_sound():
    """Walk 75 cm backwards, then two red flashes."""
    walk(distance=-0.75)
    for i in range(2):
        set_leds(color="red", duration=0.4)
        wait(seconds=0.8)
