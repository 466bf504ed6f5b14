def i_alternate_blue_orange_three_each(rounds: int = 3):
    """Dimmer timed flashes with dark gaps: blue then orange, three rounds."""
    for i in range(rounds):
        set_light(color="blue", brightness=0.6, duration=0.7)
        wait(seconds=1.0)
        set_light(color="orange", brightness=0.6, duration=0.7)
        wait(seconds=1.0)
    lights_off()
