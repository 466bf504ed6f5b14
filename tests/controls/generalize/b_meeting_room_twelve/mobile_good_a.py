def b_meeting_room_twelve(text: str = "Attention please: the meeting has moved to room 12."):
    """Announce the change of room in one sentence."""
    say(text=text)
