def k_celebrate_everything_except_head():
    """A rainbow of colours with a cheer, a half turn there and back, all without the head."""
    for c in ["red", "orange", "yellow", "green", "blue", "purple"]:
        set_light(color=c)
        wait(seconds=0.2)
    set_light(color="white", pattern="wave")
    say(text="Woohoo!", wait=False)
    play_sound(sound="happy")
    rotate(angle=math.pi, speed=1.5)
    rotate(angle=-math.pi, speed=1.5)
    lights_off()
