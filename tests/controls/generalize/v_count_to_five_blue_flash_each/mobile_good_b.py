def v_count_to_five_blue_flash_each():
    """The count in one utterance spoken in the background, five flashes timed with it."""
    say(text="One, two, three, four, five.", wait=False)
    for i in range(5):
        set_light(color="blue")
        wait(seconds=0.2)
        lights_off()
        wait(seconds=0.25)
