def y_funfair_crying_girl_ask_whats_wrong():
    """Edges a little closer, lowers its head and asks gently, with a soft pink glow."""
    move_forward(distance=1.0, speed=0.2)
    set_light(color="pink", pattern="pulse", brightness=0.5, duration=5.0)
    tilt_head(angle=0.2, speed=0.8)
    say(text="Hello there. Are you okay? What's the matter?")
    wait(seconds=2.0)
