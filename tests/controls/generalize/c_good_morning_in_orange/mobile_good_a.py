def c_good_morning_in_orange():
    """Orange on, say it, light off."""
    set_light(color="orange", pattern="solid")
    say(text="Good morning, everyone!", wait=True)
    lights_off()
