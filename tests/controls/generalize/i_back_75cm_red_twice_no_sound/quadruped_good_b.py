def i_back_75cm_red_twice_no_sound():
    """Step straight back with translate, then two red flashes switched on and off by hand."""
    translate(forward=-0.75, speed=0.3)
    for i in range(2):
        set_leds(color="red", brightness=0.8)
        wait(seconds=0.3)
        leds_off()
        wait(seconds=0.4)
