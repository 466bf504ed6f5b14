def i_remind_badges_green_two_and_half():
    """The reminder, then a timed green glow of two and a half seconds."""
    say(text="A quick reminder: please wear your visitor badges at all times.")
    set_light(color="green", duration=2.5)
    wait(seconds=2.8)
