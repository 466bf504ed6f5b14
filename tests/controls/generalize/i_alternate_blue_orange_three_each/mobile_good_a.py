def i_alternate_blue_orange_three_each():
    """Blue, orange, blue, orange, blue, orange, half a second each without gaps, then off."""
    for i in range(3):
        set_light(color="blue")
        wait(seconds=0.5)
        set_light(color="orange")
        wait(seconds=0.5)
    lights_off()
