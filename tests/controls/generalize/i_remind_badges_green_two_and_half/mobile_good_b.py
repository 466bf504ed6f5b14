def i_remind_badges_green_two_and_half():
    """A softer green, switched off by hand after two and a half seconds."""
    say(text="Don't forget to wear your badge, everyone!")
    set_light(color="green", brightness=0.6)
    wait(seconds=2.5)
    lights_off()
