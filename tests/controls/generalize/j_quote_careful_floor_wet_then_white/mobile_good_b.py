def j_quote_careful_floor_wet_then_white():
    """The words without waiting, then two white flashes by hand once they are over."""
    say(text="Careful: the floor's wet, so please, walk slowly!", wait=False)
    wait(seconds=4.0)
    for i in range(2):
        set_light(color="white", brightness=0.7)
        wait(seconds=0.4)
        lights_off()
        wait(seconds=0.4)
