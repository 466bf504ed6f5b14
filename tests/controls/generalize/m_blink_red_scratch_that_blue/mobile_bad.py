def m_blink_red_scratch_that_blue():
    """Blinks red four times and then blue four times (wrong: the red was scratched)."""
    for color in ["red", "blue"]:
        for i in range(4):
            set_light(color=color)
            wait(seconds=0.3)
            lights_off()
            wait(seconds=0.3)
