def b_meeting_room_twelve(first: str = "Excuse me, everyone.", second: str = "The meeting is now in room twelve."):
    """Chime and light up to draw attention, look around, then make the announcement in two parts."""
    play_sound(sound="chime")
    set_light(color="white", pattern="solid", brightness=0.8, duration=4.0)
    pan_head(angle=0.5, speed=1.0)
    pan_head(angle=-0.5, speed=1.0)
    look_forward(speed=1.0)
    say(text=first)
    say(text=second)
