def b_meeting_room_twelve(text: str = "Attention please: the meeting has moved."):
    """Announce that the meeting moved (wrong: it leaves out the room)."""
    say(text=text)
